// afsmc prove: the proof obligations O5-O10 of the paper's stability argument (eqs. 5-10) for a study's
// plant, controller and region, with verdicts and numbers. Exit 0 if all PASS, 1 if any FAIL or
// INCONCLUSIVE, 2 on bad input.

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign/campaign.hpp"
#include "campaign/campaign_part.hpp"
#include "campaign/collect.hpp"
#include "campaign/gating_groups.hpp"
#include "campaign/proof_logs.hpp"
#include "cli/campaign_steps.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/continue_round.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/progress.hpp"
#include "common/shard.hpp"
#include "proofs/prove.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct ProveOptions {
  std::string config;
  bool json = false;
  std::optional<std::string> starts;  // strings, parsed strictly (parse_vector.hpp): CLI11 clamps and takes ""
  std::optional<std::string> seed;    // for the default
  std::optional<std::string> jobs;
  bool no_certify = false;
  bool quiet = false;                       // no progress on stderr
  std::string shard, out;                   // --shard K/N --out part.json: compute this shard's units only, no verdict
  std::string from;                         // a merged campaign (afsmc merge) to print and judge instead of computing
  std::string next;                         // --continue: an unfinished merge whose next round this shard computes
  std::optional<std::string> certificates;  // --certificates DIR: the proof logs (check/README.md "File format")
};

const nlohmann::json& unit_of(const campaign::CampaignPart& part, const std::string& key) {
  const auto it = part.units.data.find(key);
  if (it == part.units.data.end()) throw InputError("units." + key, "missing from the merged campaign");
  return it->second;
}

double figure(const Evidence& e, const std::string& name) {
  const auto it = e.figures.find(name);
  return it == e.figures.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

// The brackets of the constants in one table: what the searches attained, what the branch-and-bound
// attained, what it proved.
void print_brackets(const std::vector<Evidence>& certs) {
  std::cout << "brackets (sup: [attained, proven upper]; lambda_min: [proven lower, attained]):\n";
  std::cout << std::left << std::setw(18) << "id" << std::setw(15) << "searched" << std::setw(15) << "bnb attained"
            << std::setw(15) << "proven" << std::setw(12) << "rel. width" << std::setw(9) << "boxes"
            << "verdict\n";
  for (const auto& e : certs) {
    const bool lower = e.id == "C.O5.lambda_min";
    if (!lower && !e.figures.count("relative_width")) continue;
    std::cout << std::left << std::setprecision(8) << std::setw(18) << e.id << std::setw(15) << figure(e, "searched")
              << std::setw(15) << figure(e, "attained") << std::setw(15)
              << figure(e, lower ? "proven_lower" : "proven_upper") << std::setw(12) << std::setprecision(3)
              << figure(e, "relative_width") << std::setw(9) << e.samples << to_string(e.verdict) << " ("
              << to_string(e.strength) << ")\n";
  }
}

void print_text(const study::Study& s, const std::vector<Evidence>& ev, const std::vector<Evidence>& certs, Verdict v) {
  std::cout << "afsmc prove: study \"" << s.name << "\": plant " << model::to_string(s.plant.variant) << ", nominal "
            << model::to_string(s.controller.nominal_variant) << ", law " << control::to_string(s.controller.law)
            << ", switching " << control::to_string(s.controller.switching.kind) << "\n";
  for (const auto& e : ev) {
    std::cout << std::left << std::setw(13) << to_string(e.verdict) << std::setw(22) << e.id << e.equation << "  "
              << e.worst_label << " = " << std::setprecision(8) << e.worst << "\n";
    for (const auto& n : e.notes) std::cout << "    " << n << "\n";
  }
  if (!certs.empty()) {
    std::cout << "certificates (interval branch-and-bound, [certify] budget):\n";
    for (const auto& e : certs) {
      std::cout << std::left << std::setw(13) << to_string(e.verdict) << std::setw(17) << e.id << std::setw(11)
                << to_string(e.strength) << e.worst_label << " = " << std::setprecision(8) << e.worst << "\n";
      for (const auto& n : e.notes) std::cout << "    " << n << "\n";
    }
    print_brackets(certs);
  }
  std::cout << "verdict: " << to_string(v) << "\n";
}

int run_prove(const ProveOptions& o) {
  if (!o.next.empty()) {
    if (!o.config.empty() || o.starts || o.seed || o.no_certify || o.json || !o.from.empty())
      throw InputError("--continue",
                       "takes the configuration and options from the merge: drop --config, --starts, --seed, "
                       "--no-certify, --json and --from");
    const int workers = o.jobs ? static_cast<int>(parse_integer(*o.jobs, "--jobs", 0, 1024)) : 0;
    return continue_round({"prove", o.next, o.shard, o.out, workers});
  }
  if (o.certificates) {
    if (!o.shard.empty() || !o.from.empty() || !o.next.empty())
      throw InputError("--certificates",
                       "needs the runs computed in this process: not with --shard, --from or --continue (a shared "
                       "campaign's runs come from other processes without their search trees)");
    if (o.no_certify) throw InputError("--certificates", "needs the certificates: drop --no-certify");
  }
  check_shard_options(o.shard, o.out, o.from);
  if (o.shard.empty() && !o.out.empty()) throw InputError("--out", "is the part file of --shard");
  if (!o.from.empty() && (!o.config.empty() || o.starts || o.seed || o.no_certify))
    throw InputError("--from",
                     "takes the configuration and options from the campaign file: drop --config, --starts, --seed and "
                     "--no-certify");
  auto [part, s] = campaign_or_study(o.config, o.from, "prove");
  if (o.starts)
    s.proof.starts = static_cast<int>(parse_integer(*o.starts, "--starts", 1, std::numeric_limits<int>::max()));
  s.proof.seed = seed_or(o.seed, s.proof.seed);
  const int jobs = o.jobs ? static_cast<int>(parse_integer(*o.jobs, "--jobs", 0, 1024)) : 0;
  proofs::validate_proof_input(s.controller, s.region, s.proof);  // e.g. CTC: exit 2 before any computing
  if (o.certificates) check_logged_pieces(s.certify.pieces);
  // The campaign of `prove`: the proof chain and the trajectory sets (campaign.hpp).
  campaign::CollectOptions co = campaign_options(o.config, false, part ? part->header.certificates : !o.no_certify);
  co.workers = jobs;
  certify::ProofRecorder recorder;
  if (o.certificates) co.recorder = &recorder;
  if (!o.shard.empty()) return write_shard("prove", "prove", s, co, {}, o.shard, o.out, "units", "print and judge");
  // On a terminal: Ipopt starts per objective, boxes per branch-and-bound run, the certificate being made.
  ProgressReporter reporter(std::cerr, ProgressReporter::wanted(o.quiet));
  const proofs::Progress progress = reporter.stage_callback();
  campaign::ProofChain chain;
  std::vector<Evidence> sets;  // R.*
  if (part) {
    chain = campaign::proof_chain_from_json(unit_of(*part, campaign::kProofChainUnit));
    sets = campaign::trajectory_sets_from_json(unit_of(*part, campaign::kTrajectorySetsUnit));
  } else {
    // The same units a shard computes, so that `prove` and `prove --from` print the same bytes.
    chain.obligations = campaign::obligations_group(s, {}, reporter.callback(), jobs);
    chain.certificates = campaign::certificates_group(s, co, chain.obligations, progress, reporter.callback());
    sets = campaign::trajectory_certificates(s, co, progress, reporter.callback());
  }
  const std::vector<Evidence>& ev = chain.obligations.items;
  std::vector<Evidence> certs;
  if (auto all = campaign::with_trajectory_sets(std::move(chain.certificates), std::move(sets)))
    certs = std::move(all->items);
  reporter.clear();
  if (o.certificates) {
    const std::vector<std::string> written = campaign::write_proof_logs(*o.certificates, s, certs, recorder);
    std::cerr << "afsmc prove: " << written.size() << " proof logs written to " << *o.certificates
              << " (re-check: afsmc check-certificate " << *o.certificates << "/*.json)\n";
  }
  // A certificate's FAIL (a violation found) fails the run; an INCONCLUSIVE one only says that the
  // searched verdict could not be raised to certified (the gate decides whether that is required).
  Verdict v = overall(ev);
  for (const auto& e : certs)
    if (e.verdict == Verdict::Fail) v = combine(v, Verdict::Fail);
  if (o.json) {
    nlohmann::json j;
    j["verdict"] = to_string(v);
    j["study"] = s.name;
    j["seed"] = s.proof.seed;
    j["starts"] = s.proof.starts;
    j["obligations"] = nlohmann::json::array();
    for (const auto& e : ev) j["obligations"].push_back(e);
    j["certificates"] = nlohmann::json::array();
    for (const auto& e : certs) j["certificates"].push_back(e);
    std::cout << j.dump(2) << "\n";
  } else {
    print_text(s, ev, certs, v);
  }
  return v == Verdict::Pass ? kExitOk : kExitRejected;
}

}  // namespace

void add_prove_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "prove", "Check the proof obligations O5-O10 (eqs. 5-10) over the study's region", run_prove);
  add_json_flag(*sub, opts->json, "the verdict, the obligations and the certificates");
  add_quiet_flag(*sub, opts->quiet);
  sub->add_option("--starts", opts->starts,
                  "Ipopt multi-starts per objective and sign orthant of s (default: proof.starts)");
  add_seed_option(*sub, opts->seed, "the start design and the sampling (default: proof.seed)");
  sub->add_option("--jobs", opts->jobs,
                  "worker processes for the Ipopt searches (default 0: one per core; 1: none); the results do not "
                  "depend on it");
  sub->add_flag("--no-certify", opts->no_certify,
                "skip the certified enclosures (interval branch-and-bound, budget in [certify]); a certificate's FAIL "
                "fails the run, an INCONCLUSIVE one does not");
  add_campaign_options(
      *sub, {&opts->shard, &opts->out, &opts->from, &opts->next},
      {"prove", "the proof campaign (the proof chain O5-O10 + C.*, the trajectory sets R.*; no verdict)",
       "print and judge"});
  add_certificates_option(*sub, opts->certificates, ", for afsmc check-certificate to re-verify");
}

}  // namespace afsmc::cli
