// The facts an enclosure that stopped carries about the switching edges (enclose/edge_straddle.hpp), on
// made-up runs whose s is known, and through the run's evidence (judge_enclosed_run).
#include <catch2/catch.hpp>

#include "enclose/edge_straddle.hpp"
#include "enclose/run_claims.hpp"

using namespace afsmc;
using namespace afsmc::enclose;

namespace {

// A run of samples whose s_1 is `s1` at sample k (s_2, s_3 inside their layers, off 0), τ_1 of width k.
EnclosureResult run_with_s1(const std::vector<Interval>& s1, bool complete = false) {
  EnclosureResult r;
  r.complete = complete;
  for (std::size_t k = 0; k < s1.size(); ++k) {
    SampleEnclosure x;
    x.t = 1e-3 * static_cast<double>(k);
    x.s = {s1[k], Interval(0.01, 0.02), Interval(-0.02, -0.01)};
    x.tau = {Interval(0.0, static_cast<double>(k)), Interval(0.0), Interval(0.0)};
    for (auto* v : {&x.e, &x.ed, &x.lambda}) *v = Vec3<Interval>::Constant(Interval(0.0));
    x.x = IVec6::Constant(Interval(0.0));
    r.samples.push_back(x);
  }
  if (!complete) {
    r.failed_sample = static_cast<long>(s1.size());
    r.failure = "sample " + std::to_string(s1.size()) + ": made up";
  }
  return r;
}

control::ControllerConfig sat_controller() {
  control::ControllerConfig c;  // AFSMC, sat, φ = 0.05
  c.switching.K = {30.0, 60.0, 40.0};
  return c;
}

}  // namespace

TEST_CASE("edge straddles: the edges s_i's enclosure straddles at the last sample, since the unbroken start",
          "[enclose]") {
  const control::ControllerConfig sat = sat_controller();
  // Straddles +φ at samples 1, 3, 4, 5 (not 2: the break), and −φ too from sample 5.
  const EnclosureResult r = run_with_s1({Interval(0.0, 0.01), Interval(0.04, 0.06), Interval(0.051, 0.2),
                                         Interval(0.0, 0.3), Interval(0.01, 0.5), Interval(-0.1, 0.9)});
  const std::vector<EdgeStraddle> x = edge_straddles(r, sat);
  REQUIRE(x.size() == 1);
  CHECK(x[0].joint == 0);
  CHECK(x[0].edges == std::vector<double>{-0.05, 0.05});
  CHECK(x[0].since == 3);  // +φ since 3 (the break at 2), −φ since 5: the earlier
  const std::string note = straddle_note(x[0], r, sat);
  CHECK_THAT(note, Catch::Contains("s1 ≈ [-0.1, 0.9] straddles joint 1's switching edges s1 = -0.05 and 0.05") &&
                       Catch::Contains("since sample 3 (t = 0.003 s)") && Catch::Contains("10 times the layer") &&
                       Catch::Contains("2 wide the sample before, 5 at the last") && Catch::Contains("2K1 = 60"));
  // An end on the edge is not a straddle: s_1 = [φ, 0.2] is on one side of it.
  CHECK(edge_straddles(run_with_s1({Interval(0.05, 0.2)}), sat).empty());
  // sign's edge is 0; tanh has none, and neither has the computed-torque law.
  control::ControllerConfig sign = sat;
  sign.switching.kind = control::Switching::Sign;
  const std::vector<EdgeStraddle> zero = edge_straddles(run_with_s1({Interval(0.1, 0.2), Interval(-0.01, 0.2)}), sign);
  REQUIRE(zero.size() == 1);
  CHECK(zero[0].edges == std::vector<double>{0.0});
  CHECK(zero[0].since == 1);
  CHECK(straddle_note(zero[0], r, sign).find("layer") == std::string::npos);
  control::ControllerConfig smooth = sat;
  smooth.switching.kind = control::Switching::Tanh;
  CHECK(edge_straddles(r, smooth).empty());
  control::ControllerConfig ctc = sat;
  ctc.kind = control::ControllerKind::Ctc;
  CHECK(edge_straddles(r, ctc).empty());
  CHECK(edge_straddles(EnclosureResult{}, sat).empty());
}

TEST_CASE("edge straddles: a stopped run's evidence names them, a complete run's does not", "[enclose]") {
  LoopSpec loop;
  loop.controller = sat_controller();
  loop.scenario.duration = 0.005;
  const std::vector<Interval> s1{Interval(0.0, 0.01), Interval(0.0, 0.3)};
  const auto run_evidence = [&](const EnclosureResult& r) {
    for (const Evidence& e : judge_enclosed_run(r, loop, ClaimThresholds{}, SetToMeet{}, "made up"))
      if (e.id == "enclose.run") return e;
    FAIL("no enclose.run");
    return Evidence{};
  };
  const Evidence stopped = run_evidence(run_with_s1(s1));
  CHECK(stopped.figures.at("edge_straddled_since.joint1") == 1);
  CHECK(std::count_if(stopped.notes.begin(), stopped.notes.end(), [](const std::string& n) {
          return n.find("straddles joint 1's switching edge s1 = 0.05") != std::string::npos;
        }) == 1);
  const Evidence complete = run_evidence(run_with_s1(s1, true));
  CHECK(complete.figures.count("edge_straddled_since.joint1") == 0);
  for (const std::string& n : complete.notes) CHECK(n.find("straddles") == std::string::npos);
}
