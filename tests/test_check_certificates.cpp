// The independent checker of proof logs (check/) on the default study's certificates: they re-check on Arb,
// and every way a certificate can lie is caught, as negative controls and seeded classes of bugs that would
// leave certify/ printing unsound certificates: a leaf's bound below the truth, a gap in the cover, an edited
// constant, a truncated or wrong-version file, a closing rule with slack, a budget-stopped run passed off as
// closed, a composite figure from the attained end of a bracket, a factored form with a term dropped, a
// condition on uncertified constants, an unsound enclosure.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "campaign/proof_logs.hpp"
#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "certify/evidence_names.hpp"
#include "certify/problems.hpp"
#include "certify/problems_reaching.hpp"
#include "certify/reaching.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/sliding_rate.hpp"
#include "check/checker.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/fnv1a.hpp"
#include "common/special_values.hpp"
#include "gate/proof_log_citations.hpp"
#include "study/load.hpp"
#include "test_helpers.hpp"

using namespace afsmc;
using certify::CertificateFile;
using certify::RunLog;
using certify::TreeNode;

namespace {

// The default study's C.* certificates and R.invariant with their proof logs, made once.
struct Logs {
  study::Study study = study::default_study();
  std::vector<Evidence> evidence;
  std::shared_ptr<certify::ProofRecorder> recorder = std::make_shared<certify::ProofRecorder>();
  std::vector<CertificateFile> files;
};

const Logs& default_logs() {
  static const Logs logs = [] {
    Logs l;
    const proofs::ProofSystem sys = campaign::proof_system(l.study);
    certify::ProofRecorder& rec = *l.recorder;
    std::vector<Evidence>& ev = l.evidence;
    ev = certify::certify_obligations(sys, l.study.certify, certify::SearchedConstants{}, {}, {}, {}, nullptr, &rec);
    const certify::TrajectorySet set =
        certify::scaled_set(sys.controller, certify::largest_scale(sys.controller, sys.region));
    ev.push_back(certify::invariance_certificate(sys, l.study.certify, set, {}, nullptr, &rec,
                                                 certify::invariance_section(set.scale)));
    for (const Evidence& e : ev) l.files.push_back(campaign::proof_log_of(l.study, e, rec));
    return l;
  }();
  return logs;
}

check::CheckOptions options() {
  check::CheckOptions o;
  o.threads = 2;
  o.max_failures = 2;  // a failing run needs no more to fail
  return o;
}

std::vector<check::CertificateCheck> check_all(const std::vector<CertificateFile>& files,
                                               const check::CheckOptions& o = options()) {
  std::vector<std::string> names;
  for (const CertificateFile& f : files) names.push_back(f.certificate);
  return check::check_logs(files, names, o);
}

// check_all with the leaves taken as proven (check/verify_run.hpp), for the rules that compose certificates
// (a constant's use, its study, what it rests on): the first section of the default logs' case re-proves
// every leaf of the same files, and this skips 1 s a section of re-proving them again.
std::vector<check::CertificateCheck> check_rules(const std::vector<CertificateFile>& files) {
  check::CheckOptions o = options();
  o.trust_leaves_for_rule_tests = true;
  return check_all(files, o);
}

const check::CertificateCheck& finding(const std::vector<check::CertificateCheck>& c, const std::string& id) {
  for (const auto& x : c)
    if (x.id == id) return x;
  FAIL("no check of " << id);
  return c.front();
}

CertificateFile& file_of(std::vector<CertificateFile>& files, const std::string& id) {
  for (auto& f : files)
    if (f.certificate == id) return f;
  FAIL("no proof log of " << id);
  return files.front();
}

bool mentions(const check::CertificateCheck& c, const std::string& text) {
  for (const std::string& p : c.problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

std::string all_problems(const check::CertificateCheck& c) {
  std::string s;
  for (const std::string& p : c.problems) s += p + "\n";
  return s;
}

// `c` fails, with a problem that mentions each of `texts`.
void check_fails_mentioning(const check::CertificateCheck& c, std::initializer_list<const char*> texts) {
  INFO(all_problems(c));
  CHECK(c.finding == check::Finding::Fails);
  for (const char* t : texts) CHECK(mentions(c, t));
}

// The checker re-proves the run as recorded: well formed, certified below its threshold, no failure.
void check_proves(const check::RunCheck& c) {
  INFO(c.problem);
  CHECK(c.well_formed);
  CHECK(c.certified_below);
  CHECK(c.failures.empty());
}

// The index of the first closed leaf of a run's tree.
std::size_t first_closed(const RunLog& r) {
  for (std::size_t k = 0; k < r.nodes.size(); ++k)
    if (r.nodes[k].kind == TreeNode::Kind::Closed) return k;
  FAIL("no closed leaf");
  return 0;
}

// A file through its JSON form (as the checker reads it).
CertificateFile round_trip(const CertificateFile& f) {
  return certify::certificate_file_from_json(nlohmann::json::parse(to_json(f).dump()));
}

}  // namespace

TEST_CASE("the default study's proof logs re-check on Arb, and each negative control and seeded class fails",
          "[check]") {
  // One case, one section per control: the logs (default_logs, ~5 s) are made once per process.
  const Logs& l = default_logs();
  SECTION("the default study's proof logs of C.* and R.invariant re-check on Arb") {
    std::vector<CertificateFile> files;
    for (const CertificateFile& f : default_logs().files) files.push_back(round_trip(f));
    const auto checks = check_all(files);
    REQUIRE(checks.size() == 8);
    for (const auto& c : checks) {
      INFO(c.id << ": " << all_problems(c));
      CHECK(c.finding == check::Finding::Holds);
    }
    CHECK(check::exit_code(checks) == 0);
    // The composed certificates rest on the others and say so; their figures are re-derived.
    CHECK(finding(checks, "C.O10.decrease").established.figures.at("upper") < 0);
    // Deterministic bytes: the same certificate's file twice.
    CHECK(to_json(default_logs().files.front()).dump() == to_json(round_trip(default_logs().files.front())).dump());
  }

  SECTION("negative control: a leaf's bound lowered below the truth fails, naming the leaf") {
    std::vector<CertificateFile> files = default_logs().files;
    CertificateFile& mu = file_of(files, "C.O5.mu");
    RunLog& run = mu.runs.at(0);
    // Every leaf above 300 lowered to it (sup ||M|| is 315.76), and the run's figures with them.
    std::size_t lowered = 0;
    for (TreeNode& n : run.nodes)
      if (n.kind == TreeNode::Kind::Closed && n.bound > 300.0) {
        n.bound = 300.0;
        ++lowered;
      }
    REQUIRE(lowered >= 1);
    run.upper = 300.0;
    mu.evidence["figures"]["proven_upper"] = 300.0;
    check_fails_mentioning(finding(check_all({round_trip(mu)}), "C.O5.mu"), {"leaf ", "above 300"});
  }

  SECTION("negative control: a leaf deleted leaves a gap in the cover, which fails") {
    std::vector<CertificateFile> files = default_logs().files;
    CertificateFile& b2 = file_of(files, "C.O9.beta2");
    nlohmann::json j = to_json(b2);
    auto& tree = j["runs"][1]["tree"];
    REQUIRE(tree.size() > 3);
    tree.erase(tree.end() - 1);  // the last leaf of the pre-order
    const CertificateFile damaged = certify::certificate_file_from_json(j);
    check_fails_mentioning(finding(check_all({damaged}), "C.O9.beta2"), {"not covered"});
  }

  SECTION("negative control: a constant edited below its proven upper end fails the condition built on it") {
    std::vector<CertificateFile> files = default_logs().files;
    for (const auto& c : check_rules(files)) {  // the unedited files hold under the rules alone
      INFO(c.id << ": " << all_problems(c));
      CHECK(c.finding == check::Finding::Holds);
    }
    CertificateFile& bound = file_of(files, "C.O9.bound");
    const double beta1 = bound.evidence["figures"]["beta1"].get<double>();
    bound.evidence["figures"]["beta1"] = 0.9 * beta1;  // β1 used below what C.O9.beta1 proves
    check_fails_mentioning(finding(check_rules(files), "C.O9.bound"), {"below the proven upper end"});
  }

  SECTION("negative control: a certificate resting on another study's proof log fails") {
    std::vector<CertificateFile> files = default_logs().files;
    // C.O9.beta1's file as if of another study (its study text differs, its config hash consistent with it):
    // well formed and checked on its own, but C.O9.bound may not take its figures.
    CertificateFile& b1 = file_of(files, "C.O9.beta1");
    b1.study += "\n# another study\n";
    b1.config_hash = fnv1a64_hex(b1.study);
    check_fails_mentioning(finding(check_rules(files), "C.O9.bound"), {"of another study"});
  }

  SECTION("negative control: a truncated file, another format version or an altered study are malformed (exit 2)") {
    const auto dir = test::temp_dir("test_check_certificates");
    const std::string text = to_json(default_logs().files.front()).dump();
    auto write = [&](const std::string& name, const std::string& body) {
      const std::string p = (dir / name).string();
      std::ofstream(p) << body;
      return p;
    };
    CHECK_NOTHROW(check::check_files({write("ok.json", text)}, options()));
    CHECK_THROWS_AS(check::check_files({write("cut.json", text.substr(0, text.size() / 2))}, options()), InputError);
    nlohmann::json j = nlohmann::json::parse(text);
    j["version"] = 2;
    CHECK_THROWS_AS(check::check_files({write("v2.json", j.dump())}, options()), InputError);
    j = nlohmann::json::parse(text);
    j["study"] = j["study"].get<std::string>() + "\n# edited\n";
    CHECK_THROWS_AS(check::check_files({write("edited.json", j.dump())}, options()), InputError);
    j = nlohmann::json::parse(text);
    j["runs"][0]["tree"].push_back(nlohmann::json::array({"open", 1.0}));  // a node too many
    CHECK_THROWS_AS(check::check_files({write("extra.json", j.dump())}, options()), InputError);
  }

  SECTION("seeded class: a box closed with its bound a few ulp above the threshold is caught") {
    std::vector<CertificateFile> files = default_logs().files;
    CertificateFile& inv = file_of(files, "R.invariant");
    RunLog& face = inv.runs.at(1);  // face_e1+: e_1 edot_1 < 0 on e_1 = +eps_1
    REQUIRE(face.below);
    const std::size_t leaf = first_closed(face);
    face.nodes[leaf].bound = 5e-324;  // "proven" ≤ +5e-324: not below 0, not inward
    face.upper = 5e-324;
    check_fails_mentioning(finding(check_all({round_trip(inv)}), "R.invariant"), {"is not below the threshold 0"});
  }

  SECTION("seeded class: a run stopped at the budget with most of its volume closed certifies nothing") {
    std::vector<CertificateFile> files = default_logs().files;
    CertificateFile& inv = file_of(files, "R.invariant");
    RunLog& face = inv.runs.at(0);  // face_s1: every leaf but one closed
    face.nodes[first_closed(face)].kind = TreeNode::Kind::Open;
    check_fails_mentioning(finding(check_all({round_trip(inv)}), "R.invariant"), {"left open"});
  }

  SECTION("seeded class: a figure taken from the attained end of a bracket instead of the proven one is caught") {
    std::vector<CertificateFile> files = default_logs().files;
    CertificateFile& b2 = file_of(files, "C.O9.beta2");
    b2.evidence["figures"]["proven_upper"] = b2.evidence["figures"]["attained"];
    check_fails_mentioning(finding(check_all({round_trip(b2)}), "C.O9.beta2"), {"proven_upper"});
  }

  SECTION("seeded class: a condition certified on a constant whose own certificate is not certified fails") {
    std::vector<CertificateFile> files = default_logs().files;
    file_of(files, "C.O9.beta1").evidence["verdict"] = "INCONCLUSIVE";  // e.g. an inverted bracket
    const auto checks = check_rules(files);
    CHECK(finding(checks, "C.O9.beta1").finding == check::Finding::Unchecked);
    check_fails_mentioning(finding(checks, "C.O9.bound"), {"rests on C.O9.beta1"});
    CHECK(finding(checks, "C.O10.decrease").finding == check::Finding::Fails);  // and what rests on that
  }

  SECTION("a report's proof logs are written, re-checked from disk and cited by the hash of their bytes") {
    const auto dir = test::temp_dir("test_check_report_logs");
    const gate::ProofLogCheck c = gate::write_checked_proof_logs(gate::report_proof_logs(dir.string()), l.study,
                                                                 l.evidence, *l.recorder, true, 2);
    REQUIRE(c.citations.size() == l.evidence.size());
    CHECK(c.all_hold());
    const std::string md = read_text_file((dir / "proof-logs.md").string(), "citation", 1 << 20);
    for (const gate::ProofLogCitation& x : c.citations) {
      INFO(x.id);
      CHECK(x.finding == "HOLDS");
      CHECK(x.hash == fnv1a64_hex(read_text_file((dir / x.file).string(), "proof log", 64 << 20)));
      CHECK(md.find("`" + x.file + "` | `" + x.hash + "`") != std::string::npos);
    }
    CHECK(gate::proof_log_gate_case(c, "logs").verdict == Verdict::Pass);
    // A log that does not hold fails the gate's case, named with its first problem, and gets its own section.
    gate::ProofLogCheck bad = c;
    bad.citations.at(1).finding = "FAILS";
    bad.citations.at(1).problems = {"leaf 7 above 300"};
    const gate::GateCase k = gate::proof_log_gate_case(bad, "logs");
    CHECK(k.verdict == Verdict::Fail);
    CHECK(k.figure.find(bad.citations[1].id + " FAILS: leaf 7 above 300") != std::string::npos);
    CHECK(gate::proof_logs_markdown(bad, "h").find("## " + bad.citations[1].id + " does not hold") !=
          std::string::npos);
    // A certificate that claims nothing certified (FAIL or INCONCLUSIVE) leaves nothing to re-check: UNCHECKED does
    // not fail the re-check; UNCHECKED for a certified PASS (no rule for it) does.
    gate::ProofLogCheck nothing = c;
    nothing.citations.at(1).claimed = "INCONCLUSIVE searched";
    nothing.citations.at(1).finding = "UNCHECKED";
    nothing.citations.at(1).problems = {"it certifies nothing this checker re-proves"};
    CHECK(nothing.all_hold());
    CHECK(gate::proof_log_gate_case(nothing, "logs").verdict == Verdict::Pass);
    CHECK(gate::proof_logs_markdown(nothing, "h").find(": nothing certified to re-check") != std::string::npos);
    nothing.citations.at(1).claimed = "PASS certified";
    CHECK_FALSE(nothing.all_hold());
    CHECK(gate::proof_log_gate_case(nothing, "logs").verdict == Verdict::Fail);
    // Not re-checked is never a pass.
    gate::ProofLogCheck unchecked = c;
    unchecked.rechecked = false;
    CHECK(gate::proof_log_gate_case(unchecked, "logs").verdict == Verdict::Fail);
    CHECK(gate::proof_logs_markdown(unchecked, "h").find("Not re-checked") != std::string::npos);
  }
}

TEST_CASE("seeded class, in certify/: a condition on constants that are not certified is not certified either",
          "[check][certify]") {
  const study::Study s = study::default_study();
  certify::CertifyConfig c = s.certify;
  c.max_boxes = 40;  // too few to close beta2's bracket: C.O9.beta2 stays INCONCLUSIVE
  const auto ev = certify::certify_obligations(campaign::proof_system(s), c, certify::SearchedConstants{}, {},
                                               {"C.O9.beta2", "C.O9.bound", "C.O10.adequacy"});
  auto get = [&](const std::string& id) {
    for (const Evidence& e : ev)
      if (e.id == id) return e;
    FAIL("no " << id);
    return ev.front();
  };
  REQUIRE_FALSE(get("C.O9.beta2").strength == Strength::Certified);
  for (const char* id : {"C.O9.bound", "C.O10.adequacy"}) {
    INFO(id);
    CHECK_FALSE((get(id).verdict == Verdict::Pass && get(id).strength == Strength::Certified));
  }
}

// A run of `p` recorded (below `threshold`, or a sup when it is NaN), then checked against the checker's own
// function of its definition.
check::RunCheck recorded_and_checked(const proofs::ProofSystem& sys, const certify::Problem& p, double threshold,
                                     certify::Outcome* outcome = nullptr) {
  certify::ProofRecorder rec;
  certify::Budget b;
  b.max_boxes = 4000;
  b.threads = 2;
  b.recorder = &rec;
  b.certificate = "test";
  const certify::Result res =
      std::isnan(threshold) ? certify::bracket_sup(p, 0.05, b) : certify::prove_below(p, threshold, b);
  if (outcome) *outcome = res.outcome;
  const std::vector<RunLog> runs = rec.runs_of("test");
  REQUIRE(runs.size() == 1);
  const RunLog r = certify::run_from_json(certify::run_json(runs[0]), "run");
  return check::verify_run(r, check::function_of(sys, r.definition, "run"), r.root, options());
}

TEST_CASE("the feedback lemma: Slotine-Li's C.OA.decrease re-checks on Arb, a form that overstates it does not",
          "[check]") {
  // configs/slotine-li.toml (docs/controllers.md): the engine's structured form with C s + K_D s (proven sup about
  // -0.41), re-proven leaf by leaf by the checker's own feedback lemma (check/loop.hpp). The true sup over D is
  // about -2.05 (s = (0, 0, phi_3): -K_D,3 phi^2 - K_3 phi): a form that overstates the decrease tenfold
  // "certifies" below -3, which is false, and the checker must refuse it.
  const proofs::ProofSystem sys =
      campaign::proof_system(study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/slotine-li.toml"));
  const certify::Problem right = certify::own_decrease_problem(sys);
  certify::Outcome outcome{};
  const check::RunCheck good = recorded_and_checked(sys, right, -0.3, &outcome);
  REQUIRE(outcome == certify::Outcome::Certified);
  check_proves(good);

  certify::Problem wrong = right;
  wrong.enclose = [right](const certify::Box& b) {
    certify::BoxEnclosure out = right.enclose(b);
    out.value = Interval(10.0) * out.value;
    for (Interval& g : out.gradient) g = Interval(10.0) * g;
    return out;
  };
  wrong.point = [right](const std::vector<double>& x) {
    certify::PointValue v = right.point(x);
    v.value *= 10.0;
    return v;
  };
  const check::RunCheck bad = recorded_and_checked(sys, wrong, -3.0, &outcome);
  REQUIRE(outcome == certify::Outcome::Certified);  // the wrong form "certifies" a false claim
  CHECK_FALSE(bad.certified_below);
  CHECK_FALSE(bad.failures.empty());
}

TEST_CASE("the mismatch lemma: a deviated, disturbed plant's sliding-rate run re-checks on Arb", "[check]") {
  // configs/robust.toml: m1, m2, m3, Iz within x(1 +- 0.1), |f_ext| <= [5, 10, 5]. R.reaching's problem for joint 1
  // (proven sup about -0.49, attained -0.53 by sampling: tests/test_certify_robust.cpp): the engine's structured
  // form with the mismatch force, re-proven leaf by leaf by the checker's own lemma (check/loop.hpp lemma_force).
  const proofs::ProofSystem sys =
      campaign::proof_system(study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/robust.toml"));
  REQUIRE(sys.region.parameter_deviation > 0);
  const certify::Problem p =
      certify::sliding_rate_problem(sys, 0, certify::region_box(sys.region), sys.controller.switching.phi[0], false);
  certify::Outcome outcome{};
  const check::RunCheck c = recorded_and_checked(sys, p, -0.45, &outcome);
  REQUIRE(outcome == certify::Outcome::Certified);
  check_proves(c);
}

namespace {

// configs/robust.toml's C.* chain with its proof logs, checked once: C.O9.force (F = sup |f_ext + w|), (9') by
// composition, (10') by the relaxation in s, and C.O10.decrease composed from them.
struct RobustLogs {
  std::vector<CertificateFile> files;
  std::vector<check::CertificateCheck> checks;
  std::map<std::string, check::Established> established;
};

const RobustLogs& robust_logs() {
  static const RobustLogs logs = [] {
    RobustLogs l;
    const study::Study st = study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/robust.toml");
    certify::ProofRecorder rec;
    certify::CertifyConfig cfg = st.certify;
    cfg.threads = 2;
    const std::vector<Evidence> ev =
        certify::certify_obligations(campaign::proof_system(st), cfg, certify::SearchedConstants{}, {},
                                     {"C.O5.mu", "C.O9.beta1", "C.O9.beta2", "C.O9.force", "C.O9.bound.robust",
                                      "C.O10.adequacy.robust", "C.O10.decrease"},
                                     {}, nullptr, &rec);
    for (const Evidence& e : ev) l.files.push_back(round_trip(campaign::proof_log_of(st, e, rec)));
    l.checks = check_all(l.files);
    for (const auto& c : l.checks) l.established[c.id] = c.established;
    return l;
  }();
  return logs;
}

// One file re-checked against the established figures of the others (as check_logs hands them over).
check::CertificateCheck recheck(const CertificateFile& f, const std::map<std::string, check::Established>& inputs) {
  return check::check_certificate(f, inputs, options());
}

}  // namespace

TEST_CASE("the corrected theorem's proof logs re-check on Arb, and an F below C.O9.force's or a (9') with more F fails",
          "[check]") {
  const RobustLogs& l = robust_logs();
  REQUIRE(l.files.size() == 7);
  std::vector<CertificateFile> files = l.files;
  REQUIRE(file_of(files, "C.O10.decrease").evidence["figures"]["composition.robust"].get<double>() == 1.0);
  for (const auto& c : l.checks) {
    INFO(c.id << ": " << all_problems(c));
    CHECK(c.finding == check::Finding::Holds);
  }
  CHECK(finding(l.checks, "C.O10.decrease").established.figures.at("upper") < 0);

  // Negative control: (9') with F_1 below C.O9.force's proven sup |f_1| (f_ext's bound alone) fails.
  CertificateFile bound = file_of(files, "C.O9.bound.robust");
  REQUIRE(recheck(bound, l.established).finding == check::Finding::Holds);
  bound.evidence["figures"]["force.joint1"] = 5.0;
  check_fails_mentioning(recheck(bound, l.established), {"below the proven sup |f_1|"});

  // Negative control: C.O9.force's joint-1 leaves lowered to f_ext's bound fail, naming a leaf.
  CertificateFile force = file_of(files, "C.O9.force");
  std::size_t lowered = 0;
  for (RunLog& r : force.runs)
    if (r.definition.kind == "loop.force" && r.definition.params.at(0) == 0.0) {
      for (TreeNode& n : r.nodes)
        if (n.kind == TreeNode::Kind::Closed && n.bound > 5.0) {
          n.bound = 5.0;
          ++lowered;
        }
      r.upper = std::min(r.upper, 5.0);
    }
  REQUIRE(lowered >= 1);
  force.evidence["figures"]["proven_upper.joint1"] = 5.0;
  check_fails_mentioning(recheck(force, l.established), {"leaf "});

  // Negative control: a decrease composed from a (10') stated for less F than (9')'s fails. The (10') itself
  // holds: its run, with the larger F, proves it for the smaller one.
  CertificateFile adequacy = file_of(files, "C.O10.adequacy.robust");
  adequacy.evidence["figures"]["force.joint2"] = 0.5 * adequacy.evidence["figures"]["force.joint2"].get<double>();
  const auto a = recheck(adequacy, l.established);
  INFO(all_problems(a));
  CHECK(a.finding == check::Finding::Holds);
  std::map<std::string, check::Established> with_less = l.established;
  with_less["C.O10.adequacy.robust"] = a.established;
  check_fails_mentioning(recheck(file_of(files, "C.O10.decrease"), with_less), {"exceeds (10')'s"});
}

TEST_CASE("seeded class: a factored form with a term dropped cannot certify itself", "[check]") {
  const proofs::ProofSystem sys = campaign::proof_system(study::default_study());
  // A corner of the region (q, q_dot, q_dd_des a tenth of their range): the same problem, fewer boxes.
  certify::Box box = certify::region_box(sys.region);
  for (int j : {0, 1, 2, 3, 4, 5, 12, 13, 14}) box.hi[j] = box.lo[j] + 0.1 * (box.hi[j] - box.lo[j]);
  // The true sliding rate of joint 2 where |s_2| >= phi_2 (R.reaching's problem), and a "factoring" of it that
  // doubles the switching term's effect (as a dropped M^-1 K sw term would on the other side): optimistic.
  const certify::Problem right = certify::sliding_rate_problem(sys, 1, box, sys.controller.switching.phi[1], false);
  certify::Problem wrong = right;
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  wrong.enclose = [sp, right](const certify::Box& b) {
    certify::BoxEnclosure out = right.enclose(b);
    if (!out.ok) return out;
    const certify::Enclosures<1> extra = certify::enclose_outputs<1>(b, [&](const auto& x, auto& o) {
      using T = std::decay_t<decltype(x[0])>;
      const auto r = certify::sliding_rate(*sp, proofs::unpack_point(x));
      const Vec3<T> push = control::switching_term(sp->controller.switching, r.s);
      o[0] = T(sabs(push[1]) /
               proofs::deviated_plant(sp->plant, proofs::unpack_point(x).dev).M(proofs::unpack_point(x).q)(1, 1));
      return true;
    });
    if (!extra.ok) return out;
    out.value = out.value - extra.value[0];  // sign(s) sdot lowered by |K sw / M| once more
    out.gradient.clear();
    return out;
  };
  wrong.point = [sp, right](const std::vector<double>& x) {  // the same factoring at points
    certify::PointValue v = right.point(x);
    const auto r = certify::sliding_rate(*sp, proofs::unpack_point(x));
    const proofs::RegionPoint<double> p = proofs::unpack_point(x);
    v.value -= std::abs(control::switching_term(sp->controller.switching, r.s)[1]) / sp->plant.M(p.q)(1, 1);
    return v;
  };
  // The true sup of sign(s_2) sdot_2 is about -7.8 (eta_2 of R.reaching): below -5 is true, below -10 false.
  certify::Outcome outcome{};
  const check::RunCheck good = recorded_and_checked(sys, right, -5.0, &outcome);
  REQUIRE(outcome == certify::Outcome::Certified);
  CHECK(good.certified_below);
  const check::RunCheck bad = recorded_and_checked(sys, wrong, -10.0, &outcome);
  REQUIRE(outcome == certify::Outcome::Certified);  // the wrong factoring "certifies" a false claim
  CHECK_FALSE(bad.certified_below);
  CHECK_FALSE(bad.failures.empty());
}

TEST_CASE("seeded class: an unsound enclosure (a product that drops a corner) is caught by the checker", "[check]") {
  const proofs::ProofSystem sys = campaign::proof_system(study::default_study());
  const certify::Problem right = certify::mass_norm_problem(sys);
  certify::Problem wrong = right;
  wrong.enclose = [right](const certify::Box& b) {
    certify::BoxEnclosure out = right.enclose(b);
    // The upper end as if q3 had been taken at its lower corner only: ||M|| grows with q3.
    certify::Box corner = b;
    corner.hi[2] = corner.lo[2];
    const certify::BoxEnclosure low = right.enclose(corner);
    if (out.ok && low.ok) out.value = Interval(out.value.lower(), std::max(out.value.lower(), low.value.upper()));
    return out;
  };
  CHECK(recorded_and_checked(sys, right, kNaN).all_proven());
  const check::RunCheck bad = recorded_and_checked(sys, wrong, kNaN);
  CHECK_FALSE(bad.all_proven());
}

TEST_CASE("seeded class: our interval type rounding to nearest instead of outward is caught", "[check]") {
  const proofs::ProofSystem sys = campaign::proof_system(study::default_study());
  const certify::Problem right = certify::mass_norm_problem(sys);
  // ||M||_2 on point boxes along q3, each "enclosed" by the double evaluation at the point, rounded to nearest
  // (within half an ulp of the exact value, on either side). The outward enclosure is never caught.
  int caught = 0, caught_outward = 0;
  const certify::Box region = right.box;
  for (int k = 0; k < 40; ++k) {
    certify::Box point = region;
    for (std::size_t j = 0; j < point.lo.size(); ++j) {
      const double t = j == 2 ? (k + 0.5) / 40.0 : 0.5;
      point.lo[j] = point.hi[j] = region.lo[j] + t * (region.hi[j] - region.lo[j]);
    }
    certify::Problem outward = right;
    outward.box = point;
    certify::Problem nearest = outward;
    nearest.enclose = [right](const certify::Box& b) {
      certify::BoxEnclosure out;
      const certify::PointValue v = right.point(b.lo);
      out.ok = v.ok;
      out.value = Interval(v.value, v.value);  // the double result taken as exact
      return out;
    };
    if (!recorded_and_checked(sys, outward, kNaN).all_proven()) ++caught_outward;
    if (!recorded_and_checked(sys, nearest, kNaN).all_proven()) ++caught;
  }
  CHECK(caught_outward == 0);
  // The checker proves nothing closer than its own enclosure (a few ulp wide here): a bound from nearest rounding
  // is refused wherever it falls, below the exact value (unsound) or just above it (true, but not proven).
  CHECK(caught == 40);
}

namespace {
// The default study's trajectory certificates R.* made afresh with their proof logs (≈ 7 s on 2 cores), in the
// order of the evidence.
struct TrajectoryLogs {
  certify::TrajectorySets sets;
  std::vector<CertificateFile> files;
  std::vector<std::string> ids;
};
TrajectoryLogs trajectory_logs() {
  const study::Study s = study::default_study();
  certify::ProofRecorder rec;
  TrajectoryLogs t;
  t.sets = certify::certify_trajectory_sets(campaign::proof_system(s), s.certify, {}, campaign::trajectory_options(s),
                                            {}, nullptr, &rec);
  for (const Evidence& e : t.sets.evidence) {
    t.files.push_back(campaign::proof_log_of(s, e, rec));
    t.ids.push_back(e.id);
  }
  return t;
}
}  // namespace

// [long] (≈ 40 s: R.sampled's 30 runs, 12 000 leaves, re-proven twice).
TEST_CASE("seeded class: R.sampled's runs made for half a sample's hold are caught by the hold's consistency",
          "[check][long]") {
  TrajectoryLogs t = trajectory_logs();
  const auto evidence_of = [&](const std::string& id) -> const Evidence& {
    for (const Evidence& e : t.sets.evidence)
      if (e.id == id) return e;
    FAIL("no " << id);
    return t.sets.evidence.front();
  };
  const CertificateFile invariant = file_of(t.files, "R.invariant");
  const CertificateFile sampled = file_of(t.files, "R.sampled");
  // R.invariant re-checked; R.settling's eta over B taken as its file claims (its own rule is not this test's).
  std::map<std::string, check::Established> inputs;
  inputs["R.invariant"] = check::check_certificate(invariant, {}, options()).established;
  inputs["R.invariant"].study_hash = invariant.config_hash;
  REQUIRE(inputs["R.invariant"].holds);
  check::Established& settling = inputs["R.settling"];
  settling.holds = true;
  settling.study_hash = sampled.config_hash;
  for (int i = 0; i < 3; ++i)
    settling.figures[certify::joint_key("eta", i)] =
        evidence_of("R.settling").figures.at(certify::joint_key("eta_set_proven", i));

  const check::CertificateCheck right = check::check_certificate(sampled, inputs, options());
  INFO(all_problems(right));
  CHECK(right.finding == check::Finding::Holds);

  // The seeded bug: every run made for the hold of Ts/2 (|dtau_j| <= Ts/2 guess_j) and the guess halved to
  // match; each leaf still holds (a smaller hold, a smaller set), but Ts sup|taudot| no longer fits the hold.
  CertificateFile half = sampled;
  for (RunLog& r : half.runs)
    if (r.definition.kind == "sampled.rate")
      for (int j = 3; j < 6; ++j) r.definition.params.at(j) *= 0.5;
  for (int i = 0; i < 3; ++i) {
    const std::string k = certify::joint_key("hold_guess_taudot", i);
    half.evidence["figures"][k] = 0.5 * half.evidence["figures"][k].get<double>();
  }
  const check::CertificateCheck wrong = check::check_certificate(round_trip(half), inputs, options());
  INFO(all_problems(wrong));
  CHECK(wrong.finding == check::Finding::Fails);
  CHECK(mentions(wrong, "not self-consistent"));
}

// The rules of R.reaching, R.invariant, R.settling and R.sampled re-derive each figure their files claim
// (margins η − Ts ρ, the largest Ts, the reaching and settling times, η over B) from the runs' bounds. Here on
// fresh logs of the default study with the leaves taken as proven (re-proving them takes ≈ 25 s: the [long]
// case above and the report's re-check do it), so that a wrong formula in certify/ fails the suite: before this
// case R.sampled's margin with Ts/2, ρ without its (1 + ε L) factor and the reaching time halved passed every
// test but the committed report's bytes. Each file HOLDS; a figure claimed past its re-derivation FAILS.
TEST_CASE("the trajectory certificates' rules re-derive every claimed figure from fresh logs of the default study",
          "[check]") {
  TrajectoryLogs t = trajectory_logs();
  const std::vector<CertificateFile>& files = t.files;
  const std::vector<std::string>& names = t.ids;
  check::CheckOptions trusted = options();
  trusted.trust_leaves_for_rule_tests = true;
  const auto checks = check::check_logs(files, names, trusted);
  REQUIRE(checks.size() == 4);
  for (const auto& c : checks) {
    INFO(c.id << ": " << all_problems(c));
    CHECK(c.finding == check::Finding::Holds);
  }
  // The check can fail: one figure at a time claimed past what the rule re-derives.
  const std::vector<std::pair<std::string, std::pair<std::string, double>>> lies = {
      {"R.sampled", {"margin.joint1", 2.0}},
      {"R.settling", {"reaching_time_bound", 0.5}},
      {"R.settling", {"settling_time_bound", 0.5}},
      {"R.reaching", {"eta_proven.joint2", 2.0}},
      {"R.settling", {"eta_set_proven.joint1", 2.0}}};
  for (const auto& [id, lie] : lies) {
    std::vector<CertificateFile> edited = files;
    nlohmann::json& figures = file_of(edited, id).evidence["figures"];
    REQUIRE(figures.contains(lie.first));
    figures[lie.first] = figures[lie.first].get<double>() * lie.second;
    const auto again = check::check_logs(edited, names, trusted);
    INFO(id << " with " << lie.first << " x " << lie.second);
    CHECK(finding(again, id).finding == check::Finding::Fails);
  }
}
