// The proof obligations O5-O10 FAIL where they must (printed model, printed law, a λ̇ that ignores the
// control, K too small, a disturbance beyond what K covers) and PASS where they should (consistent model,
// derived law, adequate K on a small region). Small starts and samples keep this quick.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "certify/point_conditions.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "proofs/objectives.hpp"
#include "proofs/obligations.hpp"
#include "proofs/prove.hpp"
#include "proofs/region_point.hpp"
#include "proofs/search.hpp"
#include "proofs/search_ledger.hpp"
#include "study/load.hpp"
#include "test_proofs_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::proofs;

namespace {

model::Model<double> printed() { return model::Model<double>(model::Variant::Printed, model::Parameters<double>{}); }

// A small region around a mid-stroke pose, errors that the configured K dominates, smooth memberships and
// sign switching (smooth in each orthant of s).
ProofSystem small_system() {
  Region r;
  r.q_lo = {-0.5, 0.5, 1.0};
  r.q_hi = {0.5, 1.0, 1.5};
  r.qd_max = {0.2, 0.2, 0.2};
  r.e_max = {0.01, 0.01, 0.01};
  r.ed_max = {0.02, 0.02, 0.02};
  r.qdd_des_max = {0.5, 0.5, 0.5};
  ProofConfig p;
  p.starts = 1;
  p.samples = 256;
  return test::gaussian_system(control::Switching::Sign, r, p);
}

SearchSettings settings(const ProofSystem& sys) { return search_settings(sys.config); }

const Evidence& find(const std::vector<Evidence>& ev, const std::string& id) {
  for (const auto& e : ev)
    if (e.id == id) return e;
  FAIL("no evidence " << id);
  return ev.front();
}

std::vector<Evidence> prove(const ProofSystem& s) { return prove_all(s.plant, s.controller, s.region, s.config); }

// prove_all's chain up to O9's constants (not the search of (9) itself), then only the O10 steps a test
// asserts on: O10.gain_scale, most of O10's cost, is left out. {O10.soundness, O10.decrease} or {O10.adequacy}.
std::vector<Evidence> prove_o10_steps(const ProofSystem& sys, bool adequacy) {
  validate_proof_input(sys.controller, sys.region, sys.config);
  const SearchSettings search = settings(sys);
  const O5Result o5 = prove_o5(sys, search);
  const O9Result o9 = prove_o9_constants(sys, search, o5.mu, o5.mu_reliable);
  if (adequacy) return {prove_o10_adequacy(sys, search, o9.constants, o9.reliable)};
  return prove_o10_decrease(sys, search, o9.constants, o9.reliable);
}

}  // namespace

TEST_CASE("O5 passes on the consistent model and fails on the printed one") {
  ProofSystem sys = small_system();
  sys.region.q_lo = {-3.14159, 0.0, 0.0};
  sys.region.q_hi = {3.14159, 2.0, 3.5};
  sys.config.starts = 4;
  const O5Result good = prove_o5(sys, settings(sys));
  CHECK(find(good.evidence, "O5.symmetric").verdict == Verdict::Pass);
  CHECK(find(good.evidence, "O5.positive_definite").verdict == Verdict::Pass);
  CHECK(find(good.evidence, "O5.positive_definite").worst == Approx(1.0).epsilon(1e-6));  // Iz at q3 = 0
  CHECK(good.mu == Approx(1.0 + 23.735183 * 3.5 * 3.5).epsilon(1e-6));                    // Iz + m3 q3² at q3 = 3.5

  sys.plant = printed();
  const O5Result bad = prove_o5(sys, settings(sys));
  const Evidence& sym = find(bad.evidence, "O5.symmetric");
  CHECK(sym.verdict == Verdict::Fail);  // A13 = (m1+m2) s c q3 but A31 = m1 s c
  CHECK(sym.worst > 1.0);
  CHECK(sym.counterexample.count("q") == 1);
  const Evidence& pd = find(bad.evidence, "O5.positive_definite");
  CHECK(pd.verdict == Verdict::Fail);  // A11 = (4 m1 sinθ1 − 4 m2 cosθ1) q3 + I3 < 0 for θ1 < 0
  CHECK(pd.worst < 0.0);
}

TEST_CASE("O6, O7, O8 hold for the derived law on the consistent model, the printed forms are reported wrong") {
  const ProofSystem sys = small_system();
  const auto o67 = prove_o6_o7(sys);
  CHECK(find(o67, "O6").verdict == Verdict::Pass);
  CHECK(find(o67, "O7").verdict == Verdict::Pass);
  CHECK(find(o67, "O6").figures.at("max_relative_residual_printed_form") > 0.1);
  CHECK(find(o67, "O7").figures.at("max_relative_residual_printed_form") > 0.1);
  const auto o8 = prove_o8(sys);
  CHECK(find(o8, "O8.nominal").verdict == Verdict::Pass);
  CHECK(find(o8, "O8.nominal").worst < 1e-12);
  CHECK(find(o8, "O8.perturbed").verdict == Verdict::Pass);
}

TEST_CASE("O8 fails for the printed law: tau lacks 2 M lambda ed") {
  ProofSystem sys = small_system();
  sys.controller.law = control::Law::Printed;
  const auto o8 = prove_o8(sys);
  const Evidence& e = find(o8, "O8.nominal");
  CHECK(e.verdict == Verdict::Fail);
  CHECK(e.worst > 1e-3);
  CHECK(e.counterexample.count("ed") == 1);
  // The accounting with the law residual w = 2 M λ ė still closes: O8.perturbed passes.
  CHECK(find(o8, "O8.perturbed").verdict == Verdict::Pass);
  CHECK(find(o8, "O8.perturbed").figures.at("max_abs_s_dot_mismatch_w") > 0.0);
}

TEST_CASE("O7 and O8 fail when lambdadot ignores that edd depends on the control") {
  ProofSystem sys = small_system();
  sys.config.lambda_rate_with_control = false;
  CHECK(find(prove_o6_o7(sys), "O7").verdict == Verdict::Fail);
  CHECK(find(prove_o8(sys), "O8.nominal").verdict == Verdict::Fail);
}

TEST_CASE("O6 fails on the printed model: its M is not symmetric, so dV/dt != s^T M sdot + 1/2 s^T Mdot s") {
  ProofSystem sys = small_system();
  sys.plant = printed();
  sys.controller.nominal_variant = model::Variant::Printed;
  sys.region.q_lo = {1.2, 0.5, 1.0};  // where the printed M is positive definite, so the loop is defined
  sys.region.q_hi = {1.6, 1.0, 1.5};
  const auto o67 = prove_o6_o7(sys);
  CHECK(find(o67, "O6").verdict == Verdict::Fail);
  CHECK(find(o67, "O7").verdict == Verdict::Pass);  // ṡ does not involve M
}

TEST_CASE("the small region passes every obligation with the configured K", "[proof]") {
  const ProofSystem sys = small_system();
  const std::vector<Evidence> ev = prove(sys);
  REQUIRE(ev.size() == 11);
  for (const auto& e : ev) {
    INFO(e.id << ": " << to_string(e.verdict) << " worst " << e.worst);
    for (const auto& n : e.notes) INFO(n);
    CHECK(e.verdict == Verdict::Pass);
  }
  CHECK(find(ev, "O10.adequacy").worst < 0.0);
  CHECK(find(ev, "O10.decrease").worst < 0.0);
  CHECK(find(ev, "O10.adequacy").figures.at("covered_error_scale") == 1.0);
  CHECK(find(ev, "O9.bound").figures.at("beta1") > 0.0);
  CHECK(find(ev, "O10.gain_scale").figures.at("sufficient_gain_scale") <= 1.05);
  // The O10 steps alone (used below) give prove_all's evidence, byte for byte.
  for (const bool adequacy : {false, true})
    for (const Evidence& e : prove_o10_steps(sys, adequacy)) CHECK(nlohmann::json(e) == nlohmann::json(find(ev, e.id)));
}

TEST_CASE("O10 adequacy fails when K is too small for the region", "[proof]") {
  ProofSystem sys = small_system();
  sys.controller.switching.K *= 0.02;
  const std::vector<Evidence> ev = prove_o10_steps(sys, true);
  const Evidence& a = find(ev, "O10.adequacy");
  CHECK(a.verdict == Verdict::Fail);
  CHECK(a.worst > 0.0);
  CHECK(a.figures.at("covered_error_scale") < 1.0);
  CHECK(a.counterexample.count("e") == 1);
}

TEST_CASE("a disturbance beyond what K covers: dV/dt > 0 where (10) holds", "[proof]") {
  ProofSystem sys = small_system();
  sys.region.fext_max = {100.0, 100.0, 100.0};
  const std::vector<Evidence> ev = prove_o10_steps(sys, false);
  CHECK(find(ev, "O10.soundness").verdict == Verdict::Fail);
  CHECK(find(ev, "O10.soundness").worst > 0.0);
  CHECK(find(ev, "O10.decrease").verdict == Verdict::Fail);
  CHECK(find(prove_o8(sys), "O8.perturbed").figures.at("max_abs_s_dot_f_ext") > 0.0);
}

TEST_CASE("fail closed: a violation is a FAIL, no violation but non-converged starts is INCONCLUSIVE") {
  SearchOutcome o;
  o.maximize = true;
  o.solver_runs = 4;
  o.converged_runs = 3;
  o.ipopt_best = -1.0;
  o.ipopt_point.assign(kRegionVariables, 0.0);
  Evidence e;
  fill_from_search(e, o, 0.0, "test");
  CHECK(e.verdict == Verdict::Inconclusive);
  o.converged_runs = 4;
  Evidence p;
  fill_from_search(p, o, 0.0, "test");
  CHECK(p.verdict == Verdict::Pass);
  o.converged_runs = 0;
  o.sampling_best = 2.0;
  o.sampling_point.assign(kRegionVariables, 0.1);
  Evidence f;
  fill_from_search(f, o, 0.0, "test");
  CHECK(f.verdict == Verdict::Fail);
  CHECK(f.worst == 2.0);
  CHECK(f.counterexample.at("q")[0] == 0.1);
  SearchOutcome none;
  Evidence n;
  fill_from_search(n, none, 0.0, "test");
  CHECK(n.verdict == Verdict::Inconclusive);
}

TEST_CASE("same input and seed give the same evidence, byte for byte") {
  const ProofSystem sys = small_system();
  const nlohmann::json a = prove_o6_o7(sys), b = prove_o6_o7(sys);
  CHECK(a.dump() == b.dump());
  const nlohmann::json c = prove_o5(sys, settings(sys)).evidence, d = prove_o5(sys, settings(sys)).evidence;
  CHECK(c.dump() == d.dump());
}

TEST_CASE("bad input is an InputError naming the field") {
  ProofSystem sys = small_system();
  sys.config.starts = 0;
  CHECK_THROWS_AS(prove(sys), InputError);
  try {
    prove(sys);
  } catch (const InputError& e) {
    CHECK(e.field() == "proof.starts");
  }
  sys = small_system();
  sys.controller.kind = control::ControllerKind::Ctc;
  CHECK_THROWS_AS(prove(sys), InputError);
  sys = small_system();
  sys.region.q_lo[1] = 3.0;
  CHECK_THROWS_AS(prove(sys), InputError);
}

TEST_CASE("the evidence of prove_all does not depend on the number of worker processes") {
  const ProofSystem s = small_system();  // sign switching: 8 cells per search, run by 1 or 3 workers
  const auto json_of = [&](int workers) {
    nlohmann::json j = nlohmann::json::array();
    for (const Evidence& e : prove_all(s.plant, s.controller, s.region, s.config, {}, {}, workers)) j.push_back(e);
    return j.dump();
  };
  const std::string one = json_of(1);
  CHECK(one.find("\"solver_runs\"") != std::string::npos);
  CHECK(json_of(3) == one);
}

TEST_CASE("a search shared by 2 or 3 shards takes each start of each cell as its own entry, bit for bit") {
  // Sign switching: 8 cells, here with 3 starts each; each start has a seeded stream of its own, so the
  // starts spread over the shards merge (first best in start order) into the outcome of one pass.
  ProofSystem sys = small_system();
  sys.config.starts = 3;
  SearchSettings st = settings(sys);
  st.workers = 1;
  const Objective obj = vdot_objective(sys);
  const SearchOutcome alone = worst_case_search(sys, obj, st);
  REQUIRE(alone.solver_runs == 24);
  auto text = [](const SearchOutcome& o) {
    nlohmann::json j{{"best", number_lossless(o.ipopt_best)},
                     {"point", o.ipopt_point},
                     {"cell", o.ipopt_cell},
                     {"runs", o.solver_runs},
                     {"converged", o.converged_runs},
                     {"rejected", o.rejected_optima},
                     {"retries", o.retries},
                     {"evaluations", o.ipopt_evaluations},
                     {"statuses", o.status_counts},
                     {"sampling", number_lossless(o.sampling_best)},
                     {"sampling_point", o.sampling_point},
                     {"cells", o.cells}};
    return j.dump();
  };
  for (const int n : {2, 3}) {
    INFO("N = " << n);
    std::map<std::string, std::string> state;
    for (int k = 1; k <= n; ++k) {
      SearchLedger ledger({}, ShardSpec{k, n}, true);
      SearchSettings mine = st;
      mine.ledger = &ledger;
      CHECK(worst_case_search(sys, obj, mine).pending);
      CHECK(ledger.entries().size() == static_cast<std::size_t>((24 - k) / n + 1));  // its share of the starts
      for (const auto& [key, bytes] : ledger.entries()) state.emplace(key, bytes);
    }
    REQUIRE(state.size() == 24);
    SearchLedger reader(state, ShardSpec{1, 1}, false);
    SearchSettings read = st;
    read.ledger = &reader;
    const SearchOutcome merged = worst_case_search(sys, obj, read);
    CHECK_FALSE(merged.pending);
    CHECK(text(merged) == text(alone));
    CHECK(reader.unused() == 0);
  }
}

// The default study with K x 1.5, a change that only strengthens (10): before the SR1 retries, 1 of 56
// starts of the (10) search ended at max_iter with BFGS crawling along a direction where the objective is
// linear, and the gate read O10 INCONCLUSIVE. The constants are those the study's searches attain.
TEST_CASE("the (10) search at K x 1.5 converges on every start once a stuck BFGS start is retried with SR1",
          "[proof]") {
  study::Study s = study::default_study();
  s.controller.switching.K *= 1.5;
  s.proof.starts = 1;
  const ProofSystem sys{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof};
  const Constants k{86.43394, 1.015983, 315.7572, 1e-2 * s.region.e_max.maxCoeff()};
  SearchSettings st = settings(sys);
  st.workers = 1;
  const SearchOutcome full = worst_case_search(sys, eq10_gap_objective(sys, k), st);
  CHECK(full.all_converged());
  CHECK(full.best() < 0);                                               // (10) holds at every point found
  CHECK(full.status_counts.count("maximum iterations exceeded") == 1);  // the first attempts that crawled
  // The same search with the BFGS retries only (from the end, then a fresh draw): a start stays unconverged.
  st.retries = 1;
  const SearchOutcome bfgs_only = worst_case_search(sys, eq10_gap_objective(sys, k), st);
  CHECK_FALSE(bfgs_only.all_converged());
  CHECK(bfgs_only.best() < 0);
}

TEST_CASE("a counterexample replays: the point evaluation of afsmc eval re-derives the searches' worst values",
          "[proof][eval]") {
  ProofSystem sys = small_system();
  sys.controller.switching.K *= 0.02;  // (10) fails: O10.adequacy FAIL with a counterexample
  const Evidence a = find(prove_o10_steps(sys, true), "O10.adequacy");
  REQUIRE(a.verdict == Verdict::Fail);
  const std::optional<std::vector<double>> x = point_of_description(a.counterexample);
  REQUIRE(x);
  const Constants k{a.figures.at("beta1"), a.figures.at("beta2"), a.figures.at("mu")};
  const certify::PointEvaluation ev = certify::evaluate_at(sys, *x, k);
  REQUIRE(ev.ok);
  CHECK(ev.outside.empty());
  bool seen = false;
  for (const auto& c : ev.conditions)
    if (c.id == "O10.adequacy") {
      seen = true;
      CHECK(c.violated());
      CHECK(c.value == Approx(a.worst).epsilon(1e-12));
    }
  CHECK(seen);
  // Without the constants the conditions that need them are not evaluated, never judged.
  for (const auto& c : certify::evaluate_at(sys, *x, std::nullopt).conditions)
    if (c.id == "O10.adequacy" || c.id == "O9.bound") {
      CHECK_FALSE(c.evaluated);
      CHECK_FALSE(c.violated());
      CHECK_FALSE(c.holds());
    }
}
