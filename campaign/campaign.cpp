#include "campaign/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "campaign/collect.hpp"
#include "campaign/evidence_from_json.hpp"
#include "campaign/gating_groups.hpp"
#include "campaign/groups.hpp"
#include "campaign/guarded_group.hpp"
#include "campaign/json_fields.hpp"
#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "certify/reaching.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/parallel_indices.hpp"
#include "common/rng.hpp"
#include "properties/properties.hpp"
#include "study/load.hpp"

namespace afsmc::campaign {
namespace {

constexpr const char* kProofChain = "proof_chain";
constexpr const char* kTrajectorySets = "trajectory_sets";
constexpr const char* kProperty = "property:";
constexpr const char* kPropertyPart = "#";
constexpr const char* kMonteCarlo = "monte_carlo:";

nlohmann::json group_json(const EvidenceGroup& g) {
  nlohmann::json items = nlohmann::json::array();
  for (const Evidence& e : g.items) items.push_back(evidence_lossless(e));
  return {{"key", g.key}, {"title", g.title}, {"gating", g.gating}, {"evidence", items}};
}

EvidenceGroup group_from(const nlohmann::json& j, const std::string& field) {
  EvidenceGroup g{json_member(j, "key", field).get<std::string>(),
                  json_member(j, "title", field).get<std::string>(),
                  json_member(j, "gating", field).get<bool>(),
                  {}};
  for (const auto& e : json_member(j, "evidence", field)) g.items.push_back(evidence_from_json(e, field + ".evidence"));
  return g;
}

sim::RunStatus run_status_of(const std::string& name, const std::string& field) {
  for (auto s : {sim::RunStatus::Ok, sim::RunStatus::MassMatrixSingular, sim::RunStatus::MassMatrixIndefinite,
                 sim::RunStatus::MassMatrixNonFinite, sim::RunStatus::Diverged, sim::RunStatus::IntegratorError,
                 sim::RunStatus::NonFinite, sim::RunStatus::Exception})
    if (name == sim::to_string(s)) return s;
  throw InputError(field, "unknown run status '" + name + "'");
}

properties::Outcome outcome_of(const std::string& name, const std::string& field) {
  using properties::Outcome;
  for (auto o : {Outcome::Holds, Outcome::Violated, Outcome::NotApplicable, Outcome::NotEvaluable})
    if (name == properties::to_string(o)) return o;
  throw InputError(field, "unknown outcome '" + name + "'");
}

bool shared_unit(const std::string& key) { return key == kProofChain || key == kTrajectorySets; }

}  // namespace

const char* const kProofChainUnit = kProofChain;
const char* const kTrajectorySetsUnit = kTrajectorySets;

bool is_campaign_command(const std::string& command) {
  return command == "report" || command == "gate" || command == "prove" || command == "check" ||
         command == "monte-carlo";
}

std::vector<std::string> campaign_unit_keys(const study::Study& run, const std::string& command) {
  if (!is_campaign_command(command)) throw std::invalid_argument("no campaign for the command '" + command + "'");
  const bool all = command == "report" || command == "gate";
  std::vector<std::string> keys;
  if (all || command == "prove") {
    keys.push_back(kProofChain);
    keys.push_back(kTrajectorySets);
  }
  if (all || command == "check")
    for (const auto& p : properties::make_suite(properties::suite_config(run))) {
      const std::size_t parts = properties::case_parts(p, run.properties.cases).size();
      if (parts == 1) keys.push_back(kProperty + p.id);
      for (std::size_t k = 0; parts > 1 && k < parts; ++k) keys.push_back(property_part_key(p.id, k));
    }
  if (all || command == "monte-carlo")
    for (int i = 0; i < run.monte_carlo.runs; ++i) keys.push_back(monte_carlo_unit_key(i));
  return keys;
}

std::string monte_carlo_unit_key(int index) { return kMonteCarlo + std::to_string(index); }

std::string property_part_key(const std::string& id, std::size_t part) {
  return kProperty + id + kPropertyPart + std::to_string(part);
}

int unit_owner(const std::vector<std::string>& keys, std::size_t position, int n) {
  if (n <= 1) return 1;
  const bool shared = chain_shared(keys, n);
  if (shared && shared_unit(keys.at(position))) return 0;  // shared by every shard, in rounds
  std::size_t before = 0;                                  // shared units before `position`
  for (std::size_t u = 0; shared && u < position; ++u) before += shared_unit(keys[u]) ? 1 : 0;
  return 1 + static_cast<int>((position - before) % static_cast<std::size_t>(n));
}

ProofChain run_proof_chain(const study::Study& s, const CollectOptions& o, const StepProgress& progress,
                           proofs::SearchLedger* ledger) {
  ProofChain c;
  c.obligations = obligations_group(s, progress, {}, o.workers, ledger);
  if (ledger == nullptr) {
    c.certificates = certificates_group(s, o, c.obligations, progress);
    return c;
  }
  // The certificates bracket the obligations' searched constants: walked once those are all known.
  if (ledger->pending() > 0) return c;
  c.certificates = certificates_group(s, o, c.obligations, progress, {}, ledger);
  if (ledger->pending() > 0) c.certificates.reset();
  return c;
}

SharedUnits walk_shared_units(const study::Study& s, const CollectOptions& o, proofs::SearchLedger& ledger,
                              bool with_sets) {
  SharedUnits w;
  w.chain = run_proof_chain(s, o, {}, &ledger);
  if (with_sets) w.sets = trajectory_certificates(s, o, {}, {}, &ledger);
  return w;
}

namespace {
void set_shared_units(const SharedUnits& w, bool with_sets, CampaignUnits& units) {
  units.data[kProofChain] = proof_chain_json(w.chain);
  if (with_sets) units.data[kTrajectorySets] = trajectory_sets_json(w.sets);
  units.ledger.clear();
}
}  // namespace

bool chain_shared(const std::vector<std::string>& keys, int n) {
  return n > 1 && std::find(keys.begin(), keys.end(), kProofChain) != keys.end();
}

ChainAssembly assemble_shared_chain(const study::Study& run, const CollectOptions& o, CampaignUnits& units,
                                    bool with_sets) {
  proofs::SearchLedger ledger(units.ledger, ShardSpec{1, 1}, false);
  const SharedUnits w = walk_shared_units(run, o, ledger, with_sets);
  const ChainAssembly a{ledger.pending(), ledger.unused()};
  if (a.pending == 0) set_shared_units(w, with_sets, units);
  return a;
}

bool trajectory_sets_run(const study::Study& s, const CollectOptions& o) {
  return o.certificates && control::is_eq3_law(s.controller.kind);
}

std::vector<Evidence> trajectory_certificates(const study::Study& s, const CollectOptions& o,
                                              const StepProgress& progress, const ProgressFn& boxes,
                                              proofs::SearchLedger* ledger) {
  if (!trajectory_sets_run(s, o)) return {};
  const proofs::ProofSystem sys = proof_system(s);
  return guarded_group(groups::kCertificates, groups::kCertificatesTitle, false,
                       [&] {
                         return EvidenceGroup{
                             groups::kCertificates, groups::kCertificatesTitle, false,
                             certify::certify_trajectory_sets(sys, s.certify, progress, campaign::trajectory_options(s),
                                                              boxes, ledger, ledger ? nullptr : o.recorder)
                                 .evidence};
                       })
      .items;
}

std::optional<EvidenceGroup> with_trajectory_sets(std::optional<EvidenceGroup> certificates,
                                                  std::vector<Evidence> trajectory_sets) {
  if (certificates)
    for (Evidence& e : trajectory_sets) certificates->items.push_back(std::move(e));
  return certificates;
}

std::optional<EvidenceGroup> certificates_group(const study::Study& s, const CollectOptions& o, const EvidenceGroup& ob,
                                                const StepProgress& progress, const ProgressFn& boxes,
                                                proofs::SearchLedger* ledger) {
  if (!o.certificates || !ob.gating) return std::nullopt;
  const proofs::ProofSystem sys = proof_system(s);
  return guarded_group(groups::kCertificates, groups::kCertificatesTitle, false, [&] {
    return EvidenceGroup{groups::kCertificates, groups::kCertificatesTitle, false,
                         certify::certify_obligations(sys, s.certify, certify::searched_constants(ob.items), progress,
                                                      {}, boxes, ledger, ledger ? nullptr : o.recorder)};
  });
}

PropertyUnit run_property_unit(const study::Study& s, const std::string& id) {
  const properties::SuiteRun r =
      properties::run_suite(properties::suite_config(s), s.properties.cases, s.properties.seed, {id});
  return {r.evidence.at(0), r.properties.at(0).gating, r.runs.at(0)};
}

std::vector<properties::RecordedCase> run_property_part_unit(const study::Study& s, const std::string& id,
                                                             std::size_t part) {
  for (const properties::Property& p : properties::make_suite(properties::suite_config(s)))
    if (p.id == id)
      return properties::evaluate_property_part(p, s.properties.cases, s.properties.seed,
                                                properties::case_parts(p, s.properties.cases).at(part));
  throw std::invalid_argument("no property " + id + " in the suite");
}

nlohmann::json property_part_json(const std::vector<properties::RecordedCase>& cases) {
  nlohmann::json out = nlohmann::json::array();
  for (const properties::RecordedCase& c : cases)
    out.push_back({{"call", c.call},
                   {"shown", c.shown},
                   {"outcome", properties::to_string(c.observation.outcome)},
                   {"value", number_lossless(c.observation.value)},
                   {"limit", number_lossless(c.observation.limit)},
                   {"detail", c.observation.detail}});
  return {{"cases", out}};
}

namespace {

std::vector<properties::RecordedCase> read_property_part(const nlohmann::json& j, const std::string& key) {
  const std::string field = "units." + key + ".cases";
  std::vector<properties::RecordedCase> out;
  const auto& cases = json_member(j, "cases", "units." + key);
  if (!cases.is_array()) throw InputError(field, "expected an array");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    properties::RecordedCase c;
    c.call = json_member(cases[i], "call", f).get<std::size_t>();
    c.shown = json_member(cases[i], "shown", f).get<std::string>();
    c.observation.outcome = outcome_of(json_member(cases[i], "outcome", f).get<std::string>(), f + ".outcome");
    c.observation.value = number_from_json(json_member(cases[i], "value", f), f + ".value");
    c.observation.limit = number_from_json(json_member(cases[i], "limit", f), f + ".limit");
    c.observation.detail = json_member(cases[i], "detail", f).get<std::string>();
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

std::vector<properties::RecordedCase> property_part_from_json(const nlohmann::json& j, const std::string& key) {
  return reading_json("units." + key, [&] { return read_property_part(j, key); });
}

const nlohmann::json& unit_data(const CampaignUnits& units, const std::string& key) {
  const auto it = units.data.find(key);
  if (it == units.data.end()) throw InputError("units." + key, "missing from the merged campaign");
  return it->second;
}

PropertyUnit property_unit_of(const study::Study& s, const properties::Property& p, const CampaignUnits& units) {
  const auto data = [&](const std::string& key) -> const nlohmann::json& { return unit_data(units, key); };
  const std::vector<properties::CaseWindow> parts = properties::case_parts(p, s.properties.cases);
  if (parts.size() == 1) return property_unit_from_json(data(kProperty + p.id), kProperty + p.id);
  std::vector<std::vector<properties::RecordedCase>> records;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string key = property_part_key(p.id, k);
    records.push_back(property_part_from_json(data(key), key));
  }
  // The run replayed from the parts' observations (rapidcheck's generation only; see case_oracle.hpp).
  const properties::SuiteConfig c = properties::suite_config(s);
  PropertyUnit u;
  std::vector<properties::RecordedCase> known;
  try {
    known = properties::merge_case_parts(parts, records);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("units.").append(kProperty).append(p.id), e.what());
  }
  u.run = properties::run_property(p, s.properties.cases, s.properties.seed, known);
  u.evidence = properties::to_evidence(p, u.run, properties::describe(c));
  u.gating = p.gating;
  return u;
}

std::vector<sim::MonteCarloRun> run_monte_carlo_units(const study::Study& s, const std::vector<int>& indices) {
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const sim::Scenario& sc = study::find_scenario(s, s.monte_carlo.scenario, "monte_carlo.scenario");
  return sim::run_monte_carlo_indices(plant, s.controller, sc, s.integrator, s.monte_carlo, indices,
                                      s.plant.torque_limit);
}

MonteCarloReport monte_carlo_report_of(const study::Study& s, const std::vector<sim::MonteCarloRun>& runs) {
  MonteCarloReport mc;
  mc.config = s.monte_carlo;
  mc.scenario = s.monte_carlo.scenario;
  mc.ran = true;
  mc.summary = sim::summarise(runs);
  for (const auto& run : runs)
    if (run.status != sim::RunStatus::Ok)
      mc.failures.push_back("run " + std::to_string(run.index) + " (seed " + std::to_string(run.draw.seed) +
                            "): " + sim::to_string(run.status) + ": " + run.message);
  return mc;
}

nlohmann::json proof_chain_json(const ProofChain& c) {
  return {{"obligations", group_json(c.obligations)},
          {"certificates", c.certificates ? group_json(*c.certificates) : nlohmann::json(nullptr)}};
}

nlohmann::json trajectory_sets_json(const std::vector<Evidence>& evidence) {
  nlohmann::json items = nlohmann::json::array();
  for (const Evidence& e : evidence) items.push_back(evidence_lossless(e));
  return {{"evidence", items}};
}

namespace {

std::vector<Evidence> read_trajectory_sets(const nlohmann::json& j) {
  const std::string field = std::string("units.") + kTrajectorySets;
  std::vector<Evidence> out;
  for (const auto& e : json_member(j, "evidence", field)) out.push_back(evidence_from_json(e, field + ".evidence"));
  return out;
}

}  // namespace

std::vector<Evidence> trajectory_sets_from_json(const nlohmann::json& j) {
  return reading_json(std::string("units.") + kTrajectorySets, [&] { return read_trajectory_sets(j); });
}

namespace {

ProofChain read_proof_chain(const nlohmann::json& j) {
  const std::string field = std::string("units.") + kProofChain;
  ProofChain c;
  c.obligations = group_from(json_member(j, "obligations", field), field + ".obligations");
  const auto& certs = json_member(j, "certificates", field);
  if (!certs.is_null()) c.certificates = group_from(certs, field + ".certificates");
  return c;
}

}  // namespace

ProofChain proof_chain_from_json(const nlohmann::json& j) {
  return reading_json(std::string("units.") + kProofChain, [&] { return read_proof_chain(j); });
}

nlohmann::json property_unit_json(const PropertyUnit& u) {
  const properties::PropertyRun& r = u.run;
  return {{"gating", u.gating},
          {"evidence", evidence_lossless(u.evidence)},
          {"run",
           {{"id", r.id},
            {"verdict", to_string(r.verdict)},
            {"seed", r.seed},
            {"cases", r.cases},
            {"passed", r.passed},
            {"not_applicable", r.not_applicable},
            {"not_evaluable", r.not_evaluable},
            {"message", r.message},
            {"counterexample", r.counterexample},
            {"worst_detail", r.worst.detail},
            {"first_failure_detail", r.first_failure.detail},
            {"classes", r.classes}}}};
}

namespace {

PropertyUnit read_property_unit(const nlohmann::json& j, const std::string& key) {
  const std::string field = "units." + key;
  PropertyUnit u;
  u.gating = json_member(j, "gating", field).get<bool>();
  u.evidence = evidence_from_json(json_member(j, "evidence", field), field + ".evidence");
  const auto& r = json_member(j, "run", field);
  const std::string rf = field + ".run";
  u.run.id = json_member(r, "id", rf).get<std::string>();
  u.run.verdict = u.evidence.verdict;
  if (to_string(u.run.verdict) != json_member(r, "verdict", rf).get<std::string>())
    throw InputError(rf + ".verdict", "differs from the evidence's verdict");
  u.run.seed = json_member(r, "seed", rf).get<std::uint64_t>();
  u.run.cases = json_member(r, "cases", rf).get<int>();
  u.run.passed = json_member(r, "passed", rf).get<int>();
  u.run.not_applicable = json_member(r, "not_applicable", rf).get<std::size_t>();
  u.run.not_evaluable = json_member(r, "not_evaluable", rf).get<std::size_t>();
  u.run.message = json_member(r, "message", rf).get<std::string>();
  u.run.counterexample = json_member(r, "counterexample", rf).get<std::string>();
  u.run.worst.detail = json_member(r, "worst_detail", rf).get<std::string>();
  u.run.first_failure.detail = json_member(r, "first_failure_detail", rf).get<std::string>();
  u.run.classes = json_member(r, "classes", rf).get<std::map<std::string, int>>();
  return u;
}

}  // namespace

PropertyUnit property_unit_from_json(const nlohmann::json& j, const std::string& key) {
  return reading_json("units." + key, [&] { return read_property_unit(j, key); });
}

nlohmann::json monte_carlo_run_json(const sim::MonteCarloRun& run) {
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& jm : run.metrics.joint) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& f : sim::joint_metric_fields()) o[f.name] = number_lossless(jm.*f.value);
    o["settled"] = jm.settled;
    o["reached"] = jm.reached;
    joints.push_back(o);
  }
  const sim::Metrics& m = run.metrics;
  return {{"index", run.index},
          {"seed", run.draw.seed},
          {"status", sim::to_string(run.status)},
          {"message", run.message},
          {"metrics",
           {{"complete", m.complete},
            {"status", m.status},
            {"nonfinite", m.nonfinite},
            {"duration", number_lossless(m.duration)},
            {"joints", joints},
            {"lyapunov_increases", m.lyapunov_increases},
            {"lyapunov_intervals_outside", m.lyapunov_intervals_outside}}}};
}

namespace {

sim::MonteCarloRun read_monte_carlo_run(const nlohmann::json& j, const std::string& key) {
  const std::string field = "units." + key;
  sim::MonteCarloRun run;
  run.index = json_member(j, "index", field).get<int>();
  run.draw.seed = json_member(j, "seed", field).get<std::uint64_t>();
  run.status = run_status_of(json_member(j, "status", field).get<std::string>(), field + ".status");
  run.message = json_member(j, "message", field).get<std::string>();
  const auto& m = json_member(j, "metrics", field);
  const std::string mf = field + ".metrics";
  run.metrics.complete = json_member(m, "complete", mf).get<bool>();
  run.metrics.status = json_member(m, "status", mf).get<std::string>();
  run.metrics.nonfinite = json_member(m, "nonfinite", mf).get<std::string>();
  run.metrics.duration = number_from_json(json_member(m, "duration", mf), mf + ".duration");
  run.metrics.lyapunov_increases = json_member(m, "lyapunov_increases", mf).get<int>();
  run.metrics.lyapunov_intervals_outside = json_member(m, "lyapunov_intervals_outside", mf).get<int>();
  const auto& joints = json_member(m, "joints", mf);
  if (!joints.is_array() || joints.size() != 3) throw InputError(mf + ".joints", "expected 3 joints");
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string jf = mf + ".joints[" + std::to_string(i) + "]";
    sim::JointMetrics& jm = run.metrics.joint[i];
    for (const auto& f : sim::joint_metric_fields())
      jm.*f.value = number_from_json(json_member(joints[i], f.name, jf), jf + "." + f.name);
    jm.settled = json_member(joints[i], "settled", jf).get<bool>();
    jm.reached = json_member(joints[i], "reached", jf).get<bool>();
  }
  return run;
}

}  // namespace

sim::MonteCarloRun monte_carlo_run_from_json(const nlohmann::json& j, const std::string& key) {
  return reading_json("units." + key, [&] { return read_monte_carlo_run(j, key); });
}

namespace {

nlohmann::json property_unit_data(const study::Study& s, const std::string& key) {
  const std::string id = key.substr(std::string(kProperty).size());
  const std::size_t hash = id.rfind(kPropertyPart);
  if (hash == std::string::npos) return property_unit_json(run_property_unit(s, id));
  return property_part_json(run_property_part_unit(s, id.substr(0, hash), std::stoul(id.substr(hash + 1))));
}

// The property units `keys` on every core, as run_suite runs properties: each a pure function of the study
// and its key, so the thread count changes when a unit runs, never its data.
std::map<std::string, nlohmann::json> property_units(const study::Study& s, const std::vector<std::string>& keys) {
  std::vector<nlohmann::json> data(keys.size());
  for_each_index_parallel(keys.size(), 0, [&](std::size_t i) { data[i] = property_unit_data(s, keys[i]); });
  std::map<std::string, nlohmann::json> out;
  for (std::size_t i = 0; i < keys.size(); ++i) out[keys[i]] = std::move(data[i]);
  return out;
}

// One walk of the shared units on `out.ledger` as shard `shard`: the cells and runs it computes added to
// the ledger, or, for one shard that finds nothing pending, the units of `out`. True while they are not.
bool walk_shared(const study::Study& s, const CollectOptions& o, const ShardSpec& shard, bool with_sets,
                 CampaignUnits& out) {
  proofs::SearchLedger ledger(out.ledger, shard, true);
  const SharedUnits w = walk_shared_units(s, o, ledger, with_sets);
  if (shard.count == 1 && ledger.pending() == 0) {
    set_shared_units(w, with_sets, out);
    return false;
  }
  out.ledger = ledger.entries();
  return true;
}

}  // namespace

CampaignUnits run_campaign_shard(const study::Study& loaded, const CollectOptions& o, const ShardSpec& shard,
                                 const std::string& command, const CampaignUnits* base) {
  const study::Study s = o.quick ? quick_study(loaded, nullptr) : loaded;
  const std::vector<std::string> keys = campaign_unit_keys(s, command);
  const bool with_sets = std::find(keys.begin(), keys.end(), kTrajectorySets) != keys.end();
  CampaignUnits out;
  if (base) {
    // A later round: the units are the first round's; only the shared ones go on: N > 1 shards walk them
    // once (this round's share), one shard walks on until they are units, using everything computed before.
    out = *base;
    if (out.data.count(kProofChain)) return out;
    while (walk_shared(s, o, shard, with_sets, out) && shard.count == 1) continue;
    return out;
  }
  if (chain_shared(keys, shard.count)) walk_shared(s, o, shard, with_sets, out);
  std::vector<int> runs;
  std::vector<std::string> property_keys;
  for (std::size_t u = 0; u < keys.size(); ++u) {
    if (unit_owner(keys, u, shard.count) != shard.index) continue;
    const std::string& key = keys[u];
    if (key == kProofChain) {
      out.data[key] = proof_chain_json(run_proof_chain(s, o));
    } else if (key == kTrajectorySets) {
      out.data[key] = trajectory_sets_json(trajectory_certificates(s, o));
    } else if (key.rfind(kProperty, 0) == 0) {
      property_keys.push_back(key);
    } else {
      runs.push_back(std::stoi(key.substr(std::string(kMonteCarlo).size())));
    }
  }
  for (auto& [key, data] : property_units(s, property_keys)) out.data[key] = std::move(data);
  for (const sim::MonteCarloRun& r : run_monte_carlo_units(s, runs))
    out.data[monte_carlo_unit_key(r.index)] = monte_carlo_run_json(r);
  return out;
}

}  // namespace afsmc::campaign
