// afsmc eval: replays a point of the proof region, every condition of the stability argument evaluated there
// (certify/point_conditions.hpp): a counterexample's values re-derived from the study alone. Exit 0 when no
// condition asked at the point is violated, 1 when one is, 2 on bad input, 3 when the model cannot be
// evaluated there.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/evidence_from_json.hpp"
#include "campaign/study_systems.hpp"
#include "certify/point_conditions.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/fnv1a.hpp"
#include "common/json_input.hpp"
#include "common/limits.hpp"
#include "common/text.hpp"
#include "proofs/region_point.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct EvalOptions {
  std::string config, point, constants, from_evidence, results;
  bool json = false;
};

double parse_number(const std::string& text, const std::string& option, const std::string& key) {
  const std::optional<double> x = finite_number(text);
  if (!x) throw InputError(option, key + " = " + quote_input(text) + " is not a finite number");
  return *x;
}

// "k=v,k=v,...": every key once, each among `names`; all of them when `all`.
std::map<std::string, double> parse_pairs(const std::string& text, const std::string& option,
                                          const std::vector<std::string>& names, bool all) {
  std::map<std::string, double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw InputError(option, quote_input(item) + " is not key=value");
    const std::string key = item.substr(0, eq);
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(option, "unknown key " + quote_input(key) + " (known: " + known + ")");
    }
    if (out.count(key)) throw InputError(option, "key " + key + " given twice");
    out[key] = parse_number(item.substr(eq + 1), option, key);
  }
  if (text.empty() || text.back() == ',') throw InputError(option, "empty or trailing comma in " + quote_input(text));
  if (all) {
    std::string missing;
    for (const auto& n : names)
      if (!out.count(n)) missing += (missing.empty() ? "" : ", ") + n;
    if (!missing.empty()) throw InputError(option, "missing " + missing + " (every variable of the point is needed)");
  }
  return out;
}

// The evidence `id` of a results.json: its counterexample as a region point, its constants when it has them.
struct FromEvidence {
  std::vector<double> point;
  std::optional<proofs::Constants> constants;
  std::string config_hash;  // of the study the results are of
};

FromEvidence from_results(const std::string& path, const std::string& id) {
  const nlohmann::json j = read_json_file(path, "results file", limits::kMaxInputFileBytes * 64, path);
  FromEvidence out;
  if (!j.contains("reproducibility") || !j["reproducibility"].contains("config_hash_fnv1a64") ||
      !j["reproducibility"]["config_hash_fnv1a64"].is_string())
    throw InputError("--results", path +
                                      " has no reproducibility.config_hash_fnv1a64 (not a results.json of afsmc "
                                      "report)");
  out.config_hash = j["reproducibility"]["config_hash_fnv1a64"].get<std::string>();
  if (!j.contains("groups") || !j["groups"].is_array()) throw InputError("--results", path + " has no groups");
  std::optional<Evidence> found;
  for (const auto& g : j["groups"]) {
    if (!g.contains("evidence") || !g["evidence"].is_array()) continue;
    for (const auto& item : g["evidence"]) {
      if (!item.contains("id") || item["id"] != id) continue;
      const Evidence e = campaign::evidence_from_json(item, id);
      if (found && found->counterexample != e.counterexample)
        throw InputError("--from-evidence", id + " appears in " + path +
                                                " more than once with different counterexamples: replay it with "
                                                "--point");
      if (!found) found = e;
    }
  }
  if (!found) throw InputError("--from-evidence", "no evidence " + quote_input(id) + " in " + path);
  const auto& cx = found->counterexample;
  const std::optional<std::vector<double>> point = proofs::point_of_description(cx);
  if (!point) {
    std::string have;
    for (const auto& [k, v] : cx) have += (have.empty() ? "" : ", ") + k;
    throw InputError("--from-evidence", id + "'s counterexample is not a point of the proof region (its parts: " +
                                            (have.empty() ? std::string("none") : have) +
                                            "); a model point replays with afsmc model, a run with afsmc simulate");
  }
  out.point = *point;
  const auto& f = found->figures;
  if (f.count("beta1") && f.count("beta2") && f.count("mu"))
    out.constants = proofs::Constants{f.at("beta1"), f.at("beta2"), f.at("mu")};
  return out;
}

std::string num(double x) {
  std::ostringstream o;
  o.precision(10);
  o << x;
  return o.str();
}

std::string vec(const Vec3<double>& v) { return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]"; }

int run_eval(const EvalOptions& o) {
  if (o.point.empty() == o.from_evidence.empty())
    throw InputError("--point", "give either --point k=v,... or --from-evidence ID --results results.json");
  if (!o.from_evidence.empty() && o.results.empty())
    throw InputError("--from-evidence", "needs --results results.json (the report's, which holds the study)");
  if (!o.results.empty() && o.from_evidence.empty()) throw InputError("--results", "is read for --from-evidence ID");
  std::vector<double> x;
  std::optional<proofs::Constants> k;
  const study::Study s = load_study(o.config);
  std::string source;
  if (!o.from_evidence.empty()) {
    FromEvidence fe = from_results(o.results, o.from_evidence);
    const std::string hash = fnv1a64_hex(study::to_toml(s));
    if (fe.config_hash != hash)
      throw InputError("--config", o.results + " is of another configuration (hash " + fe.config_hash +
                                       ", this one's " + hash + "): give the --config of its report");
    x = fe.point;
    k = fe.constants;
    source = "the counterexample of " + o.from_evidence + " in " + o.results;
  } else {
    const std::vector<std::string>& names = certify::point_variable_names();
    const std::map<std::string, double> p = parse_pairs(o.point, "--point", names, true);
    for (const auto& n : names) x.push_back(p.at(n));
    source = "--point";
  }
  if (!o.constants.empty()) {
    const auto c = parse_pairs(o.constants, "--constants", {"beta1", "beta2", "mu"}, true);
    k = proofs::Constants{c.at("beta1"), c.at("beta2"), c.at("mu")};
  }
  const proofs::ProofSystem sys = campaign::proof_system(s);
  const certify::PointEvaluation ev = certify::evaluate_at(sys, x, k);
  if (!ev.ok) throw ModelError("the plant's M(q) at the point is not regular and positive definite: no closed loop");
  int violated = 0;
  for (const auto& c : ev.conditions) violated += c.violated() ? 1 : 0;
  if (o.json) {
    nlohmann::json j;
    j["point"] = x;
    j["inside_region"] = ev.outside.empty();
    j["outside"] = ev.outside;
    j["s"] = {ev.loop.u.s[0], ev.loop.u.s[1], ev.loop.u.s[2]};
    j["V"] = ev.loop.V;
    j["Vdot"] = ev.loop.Vdot;
    for (const auto& c : ev.conditions)
      j["conditions"].push_back({{"id", c.id},
                                 {"equation", c.equation},
                                 {"quantity", c.quantity},
                                 {"relation", c.relation},
                                 {"value", c.evaluated ? nlohmann::json(c.value) : nlohmann::json(nullptr)},
                                 {"asked", c.asked},
                                 {"evaluated", c.evaluated},
                                 {"verdict", c.violated() ? "VIOLATED"
                                             : c.holds()  ? "holds"
                                                          : "not judged"}});
    j["violated"] = violated;
    std::cout << j.dump(2) << "\n";
    return violated ? kExitRejected : kExitOk;
  }
  std::cout << "afsmc eval: study " << s.name << ", point from " << source << "\n";
  if (ev.outside.empty()) std::cout << "  inside the region\n";
  for (const auto& w : ev.outside) std::cout << "  outside the region: " << w << "\n";
  const auto& c = ev.loop;
  std::cout << "  s = " << vec(c.u.s) << ", lambda = " << vec(c.u.lambda) << ", lambda_rate = " << vec(c.lambda_rate)
            << "\n  V = " << num(c.V) << ", dV/dt = " << num(c.Vdot) << ", tau = " << vec(c.u.tau) << "\n";
  if (k)
    std::cout << "  constants: beta1 = " << num(k->beta1) << ", beta2 = " << num(k->beta2) << ", mu = " << num(k->mu)
              << (o.constants.empty() ? " (the evidence's)" : " (--constants)") << "\n";
  for (const auto& q : ev.conditions) {
    const char* verdict = !q.evaluated ? "not evaluated" : !q.asked ? "not asked" : q.holds() ? "holds" : "VIOLATED";
    std::cout << "  " << verdict << "  " << q.id << " (" << q.equation << "): " << q.quantity << " = "
              << (q.evaluated ? num(q.value) : std::string("-")) << ", asked " << q.relation << " where " << q.where;
    if (!q.evaluated) std::cout << " (needs the constants: --constants beta1=..,beta2=..,mu=..)";
    std::cout << "\n";
  }
  std::cout << "afsmc eval: " << violated << (violated == 1 ? " condition" : " conditions")
            << " violated at the point\n";
  return violated ? kExitRejected : kExitOk;
}

}  // namespace

void add_eval_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(app, action, "eval",
                                       "Replay a point of the proof region: every condition of the stability argument "
                                       "evaluated there (exit 1 when one asked there is violated)",
                                       run_eval);
  sub->add_option("--point", opts->point,
                  "the point: q1=..,q2=..,q3=..,qd1..3,e1..3,ed1..3,qdd_des1..3,f_ext1..3,dev_m1,dev_m2,dev_m3,dev_Iz "
                  "(all 22)");
  sub->add_option("--constants", opts->constants, "beta1=..,beta2=..,mu=..: the constants of (9) and (10)");
  sub->add_option("--from-evidence", opts->from_evidence,
                  "the id of an evidence in --results whose counterexample (and constants) to replay");
  sub->add_option("--results", opts->results,
                  "a report's results.json (of the study --config names: its configuration hash is compared)");
  add_json_flag(*sub, opts->json, "the point, its values and every condition");
}

}  // namespace afsmc::cli
