// Every class of bad configuration is refused with an InputError naming the full key path and the reason.
// Each case pairs the bad text with a near-identical good one, so a check that fires on everything fails too.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "study/load.hpp"

using namespace afsmc;

namespace {

struct Case {
  std::string what;
  std::string good;    // accepted
  std::string bad;     // refused
  std::string field;   // InputError::field() of the refusal
  std::string reason;  // a phrase the message must contain
};

// Two scenarios, so that paths like scenarios[1] exist (Monte Carlo must then name one of them).
const std::string kTwo = R"(monte_carlo.scenario = "a"
[[scenarios]]
name = "a"
[[scenarios]]
name = "b"
)";

// [controller.fuzzy] rules: `rows` rows of five "S", row `short_row` one set short, rules[1][3] = `set13`.
std::string rule_table(int rows = 5, int short_row = -1, const std::string& set13 = "S") {
  std::string t = "[controller.fuzzy]\nrules = [";
  for (int r = 0; r < rows; ++r) {
    t += r ? ",[" : "[";
    for (int c = 0; c < (r == short_row ? 4 : 5); ++c)
      t += std::string(c ? "," : "") + "\"" + (r == 1 && c == 3 ? set13 : "S") + "\"";
    t += "]";
  }
  return t + "]";
}

const std::vector<Case> kCases = {
    // actuator limits: > 0, inf allowed (no limit), NaN refused
    {"torque limit zero", "[plant]\ntorque_limit = [30.0, inf, 200.0]", "[plant]\ntorque_limit = [0.0, inf, 200.0]",
     "plant.torque_limit[0]", "must be > 0"},
    {"torque limit NaN", "[plant]\ntorque_limit = [inf, inf, inf]", "[plant]\ntorque_limit = [inf, nan, inf]",
     "plant.torque_limit[1]", "must be > 0"},
    // unknown keys, at every level
    {"unknown top-level key", "name = \"x\"", "nmae = \"x\"", "nmae", "unknown key"},
    {"unknown table", "[plant]\nm1 = 1.0", "[plants]\nm1 = 1.0", "plants", "unknown key"},
    {"unknown nested key", "[controller.fuzzy]\ngaussian_width = 0.3", "[controller.fuzzy]\nwidth = 0.3",
     "controller.fuzzy.width", "allowed: membership, e_universe"},
    {"unknown key in a scenario", "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\nduration = 2.0",
     "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\nduration = 2.0\nspeed = 1.0", "scenarios[0].speed",
     "unknown key"},
    {"unknown key in a scenario's trajectory",
     "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\n[scenarios.trajectory]\nseed = 3",
     "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\n[scenarios.trajectory]\nsead = 3",
     "scenarios[0].trajectory.sead", "unknown key"},
    {"branch-and-bound pieces below 1", "[certify]\npieces = 8", "[certify]\npieces = 0", "certify.pieces",
     "must be in 1..4096"},
    {"branch-and-bound pieces above the cap", "[certify]\npieces = 4096", "[certify]\npieces = 4097", "certify.pieces",
     "must be in 1..4096"},
    {"rk4 substeps below 1", "[integrator]\nmethod = \"rk4\"\nrk4_substeps = 2",
     "[integrator]\nmethod = \"rk4\"\nrk4_substeps = 0", "integrator.rk4_substeps", ">= 1"},
    {"unknown integration method", "[integrator]\nmethod = \"cvode\"", "[integrator]\nmethod = \"euler\"",
     "integrator.method", "cvode"},
    // wrong types
    {"string for a number", "[plant]\nm1 = 36", "[plant]\nm1 = \"heavy\"", "plant.m1",
     "expected a number, got a string"},
    {"float for an integer", "[monte_carlo]\nruns = 6", "[monte_carlo]\nruns = 6.5", "monte_carlo.runs",
     "expected an integer"},
    {"number for a boolean", "[region]\noutside_boundary_layer = false", "[region]\noutside_boundary_layer = 0",
     "region.outside_boundary_layer", "expected a boolean"},
    {"number for a string", "name = \"x\"", "name = 3", "name", "expected a string"},
    {"value for a table", "[controller]\nkind = \"smc\"", "controller = 3", "controller", "expected a table"},
    {"table for scenarios", kTwo, "[scenarios]\nname = \"a\"", "scenarios", "expected an array of tables"},
    {"string inside a vector", "[controller.switching]\nK = [1, 2, 3]", "[controller.switching]\nK = [1, \"2\", 3]",
     "controller.switching.K[1]", "expected a number"},
    {"integer out of range", "[proof]\nstarts = 3", "[proof]\nstarts = 9999999999", "proof.starts", "out of range"},
    {"negative seed", "[proof]\nseed = 0", "[proof]\nseed = -1", "proof.seed", "out of range"},
    // vectors of the wrong length
    {"3-vector with 2 elements", "[controller.switching]\nK = [1, 2, 3]", "[controller.switching]\nK = [1, 2]",
     "controller.switching.K", "expected an array of 3 numbers, got 2 elements"},
    {"3-vector with 4 elements", "[region]\nqd_max = [1, 2, 3]", "[region]\nqd_max = [1, 2, 3, 4]", "region.qd_max",
     "got 4 elements"},
    {"scalar for a 3-vector", "[plant]\nviscous = [0, 0, 0]", "[plant]\nviscous = 0.0", "plant.viscous",
     "expected an array of 3 numbers"},
    {"5 singletons with 4", "[controller.fuzzy]\noutput = [1, 2, 3, 4, 5]", "[controller.fuzzy]\noutput = [1, 2, 3, 4]",
     "controller.fuzzy.output", "expected an array of 5 numbers"},
    {"rule table with 4 rows", rule_table(), rule_table(4), "controller.fuzzy.rules", "5 rows"},
    {"rule row with 4 sets", rule_table(), rule_table(5, 2), "controller.fuzzy.rules[2]", "5 output sets"},
    // unknown names
    {"unknown plant variant", "[plant]\nvariant = \"printed\"", "[plant]\nvariant = \"foo\"", "plant.variant",
     "allowed: printed or lagrangian"},
    {"unknown nominal variant", "[controller.nominal]\nvariant = \"printed\"",
     "[controller.nominal]\nvariant = \"exact\"", "controller.nominal.variant", "unknown value \"exact\""},
    {"unknown law", "[controller]\nlaw = \"printed\"", "[controller]\nlaw = \"eq3\"", "controller.law",
     "allowed: printed or derived"},
    {"unknown controller kind", "[controller]\nkind = \"ctc\"", "[controller]\nkind = \"pid\"", "controller.kind",
     "allowed: afsmc, smc, ctc, slotine_li"},
    {"unknown switching", "[controller.switching]\nkind = \"tanh\"", "[controller.switching]\nkind = \"relay\"",
     "controller.switching.kind", "allowed: sign, sat or tanh"},
    {"unknown membership", "[controller.fuzzy]\nmembership = \"gaussian\"", "[controller.fuzzy]\nmembership = \"bell\"",
     "controller.fuzzy.membership", "allowed: triangular or gaussian"},
    {"unknown integrator mode", "[integrator]\nmode = \"continuous\"\nmethod = \"cvode\"",
     "[integrator]\nmode = \"discrete\"", "integrator.mode", "allowed: sampled-data or continuous"},
    {"rk4 in continuous mode", "[integrator]\nmode = \"continuous\"\nmethod = \"cvode\"",
     "[integrator]\nmode = \"continuous\"\nmethod = \"rk4\"", "integrator.method", "no error control"},
    {"unknown trajectory kind", (kTwo + "[scenarios.trajectory]\nkind = \"quintic\""),
     (kTwo + "[scenarios.trajectory]\nkind = \"zigzag\""), "scenarios[1].trajectory.kind",
     "allowed: constant, quintic, sinusoidal or uncertain"},
    {"unknown disturbance kind", (kTwo + "[scenarios.disturbance]\nkind = \"step\""),
     (kTwo + "[scenarios.disturbance]\nkind = \"gust\""), "scenarios[1].disturbance.kind",
     "allowed: none, constant, sinusoidal, noise or step"},
    {"unknown rule output set", rule_table(5, -1, "L"), rule_table(5, -1, "XL"), "controller.fuzzy.rules[1][3]",
     "allowed: S, MS, M, ML or L"},
    // out-of-range values
    {"negative plant mass", "[plant]\nm2 = 1.0", "[plant]\nm2 = -1.0", "plant.m2", "must be > 0"},
    {"zero nominal mass", "[controller.nominal]\nm3 = 20.0", "[controller.nominal]\nm3 = 0.0", "controller.nominal.m3",
     "must be > 0"},
    {"negative friction", "[plant]\nviscous = [0, 1, 0]", "[plant]\nviscous = [0, -1, 0]", "plant.viscous[1]", ">= 0"},
    {"lambda singleton zero", "[controller.fuzzy]\noutput = [4, 6, 1, 10, 12]",
     "[controller.fuzzy]\noutput = [4, 6, 0, 10, 12]", "controller.fuzzy.output[2]", "must be > 0"},
    {"lambda singleton negative", "[controller.fuzzy]\noutput = [0.5, 6, 8, 10, 12]",
     "[controller.fuzzy]\noutput = [-4, 6, 8, 10, 12]", "controller.fuzzy.output[0]", "must be > 0"},
    {"phi nan with sign", "[controller.switching]\nkind = \"sign\"\nphi = [0.05, 0.0, 0.05]",
     "[controller.switching]\nkind = \"sign\"\nphi = [nan, nan, nan]", "controller.switching.phi[0]",
     "must be a finite number"},
    {"phi zero with sat", "[controller.switching]\nkind = \"sign\"\nphi = [0.05, 0.0, 0.05]",
     "[controller.switching]\nkind = \"sat\"\nphi = [0.05, 0.0, 0.05]", "controller.switching.phi[1]", "must be > 0"},
    {"phi negative with tanh", "[controller.switching]\nkind = \"tanh\"\nphi = [0.05, 0.05, 0.01]",
     "[controller.switching]\nkind = \"tanh\"\nphi = [0.05, 0.05, -0.01]", "controller.switching.phi[2]",
     "must be > 0"},
    {"negative K", "[controller.switching]\nK = [0, 60, 40]", "[controller.switching]\nK = [-30, 60, 40]",
     "controller.switching.K[0]", ">= 0"},
    {"empty e universe", "[controller.fuzzy]\ne_universe = [1, 0.1, 1]", "[controller.fuzzy]\ne_universe = [1, 0, 1]",
     "controller.fuzzy.e_universe[1]", "must be > 0"},
    {"negative ė universe", "[controller.fuzzy]\ned_universe = [2, 2, 2]",
     "[controller.fuzzy]\ned_universe = [2, 2, -2]", "controller.fuzzy.ed_universe[2]", "must be > 0"},
    {"non-positive smc lambda", "[controller]\nlambda = [8, 8, 8]", "[controller]\nlambda = [8, 0, 8]",
     "controller.lambda[1]", "must be > 0"},
    {"Ts zero", "[integrator]\nsample_time = 0.002", "[integrator]\nsample_time = 0.0", "integrator.sample_time",
     "must be > 0"},
    {"rtol negative", "[integrator]\nrtol = 1e-6", "[integrator]\nrtol = -1e-6", "integrator.rtol", "must be > 0"},
    {"atol zero", "[integrator]\natol = 1e-12", "[integrator]\natol = 0.0", "integrator.atol", "must be > 0"},
    {"infinite divergence bound", "[integrator]\ndivergence_bound = 1e6", "[integrator]\ndivergence_bound = inf",
     "integrator.divergence_bound", "finite"},
    {"region lo > hi", "[region]\nq_lo = [0, 0, 1]\nq_hi = [1, 1, 1]", "[region]\nq_lo = [0, 0, 2]\nq_hi = [1, 1, 1]",
     "region.q_lo[2]", "must be <= region.q_hi[2]"},
    {"region negative velocity bound", "[region]\nqd_max = [0, 1, 1]", "[region]\nqd_max = [1, -1, 1]",
     "region.qd_max[1]", ">= 0"},
    {"region NaN error bound", "[region]\ne_max = [1, 1, 1]", "[region]\ne_max = [nan, 1, 1]", "region.e_max[0]",
     "finite"},
    {"region deviation 1", "[region]\nparameter_deviation = 0.99", "[region]\nparameter_deviation = 1.0",
     "region.parameter_deviation", "[0, 1)"},
    {"scenario duration zero", "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\nduration = 0.5",
     "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\nduration = 0", "scenarios[0].duration", "must be > 0"},
    {"trajectory duration negative",
     "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\n[scenarios.trajectory]\nduration = 2.0",
     "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\n[scenarios.trajectory]\nduration = -2.0",
     "scenarios[0].trajectory.duration", "must be > 0"},
    {"disturbance amplitude negative", (kTwo + "[scenarios.disturbance]\namplitude = [1, 1, 1]"),
     (kTwo + "[scenarios.disturbance]\namplitude = [1, 1, -1]"), "scenarios[1].disturbance.amplitude[2]", ">= 0"},
    {"Monte Carlo runs zero", "[monte_carlo]\nruns = 1", "[monte_carlo]\nruns = 0", "monte_carlo.runs", ">= 1"},
    {"Monte Carlo deviation negative", "[monte_carlo]\nparameter_deviation = 0.0",
     "[monte_carlo]\nparameter_deviation = -0.1", "monte_carlo.parameter_deviation", "[0, 1)"},
    {"proof tolerance zero", "[proof]\ntolerance = 1e-6", "[proof]\ntolerance = 0.0", "proof.tolerance", "must be > 0"},
    {"property cases zero", "[properties]\ncases = 1", "[properties]\ncases = 0", "properties.cases", ">= 1"},
    {"empty study name", "name = \"n\"", "name = \"\"", "name", "must not be empty"},
    // scenario names and references
    {"unknown scenario reference", "[monte_carlo]\nscenario = \"uncertain\"", "[monte_carlo]\nscenario = \"figure5\"",
     "monte_carlo.scenario", "unknown scenario \"figure5\" (defined: constant, uncertain)"},
    {"reference to a replaced scenario",
     "[monte_carlo]\nscenario = \"b\"\n[[scenarios]]\nname = \"a\"\n[[scenarios]]\nname = \"b\"",
     "[[scenarios]]\nname = \"a\"\n[[scenarios]]\nname = \"b\"", "monte_carlo.scenario", "(defined: a, b)"},
    {"duplicate scenario name",
     "[[scenarios]]\nname = \"a\"\n[[scenarios]]\nname = \"b\"\n[monte_carlo]\nscenario = \"a\"",
     "[[scenarios]]\nname = \"a\"\n[[scenarios]]\nname = \"a\"\n[monte_carlo]\nscenario = \"a\"", "scenarios[1].name",
     "duplicate scenario name \"a\" (also scenarios[0])"},
    {"missing scenario name", "monte_carlo.scenario = \"a\"\n[[scenarios]]\nname = \"a\"\nduration = 1.0",
     "monte_carlo.scenario = \"a\"\n[[scenarios]]\nduration = 1.0", "scenarios[0].name", "required"},
    {"scenario name with a space", "monte_carlo.scenario = \"step-1_b\"\n[[scenarios]]\nname = \"step-1_b\"",
     "monte_carlo.scenario = \"step 1\"\n[[scenarios]]\nname = \"step 1\"", "scenarios[0].name", "letters, digits"},
    {"no scenarios", kTwo, "scenarios = []", "scenarios", "at least one"},
};

}  // namespace

TEST_CASE("each bad configuration is refused with its key path and reason, its good twin accepted", "[study]") {
  for (const Case& c : kCases) {
    INFO(c.what << "\n  good:\n" << c.good << "\n  bad:\n" << c.bad);
    CHECK_NOTHROW(study::parse_study(c.good, "good.toml"));
    try {
      study::parse_study(c.bad, "bad.toml");
      FAIL_CHECK("accepted: " << c.what);
    } catch (const InputError& e) {
      CHECK(e.field() == c.field);
      CHECK_THAT(e.what(), Catch::Contains(c.reason));
    }
  }
}

TEST_CASE("a value set in the file is located in the message and named by its key path", "[study]") {
  try {
    study::parse_study("name = \"x\"\n\n[plant]\nm1 = 1.0\nm2 = -3.0\n", "cfg/plant.toml");
    FAIL("negative mass accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "plant.m2");
    CHECK_THAT(e.what(), Catch::Contains("(at cfg/plant.toml:5:6)"));
  }
  try {
    study::parse_study("[controller.fuzzy]\noutput = [4, 6, 0, 10, 12]\n", "f.toml");
    FAIL("zero singleton accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "controller.fuzzy.output[2]");
    CHECK_THAT(e.what(), Catch::Contains("(at f.toml:2:17)"));
  }
}

TEST_CASE("a TOML syntax error names the file, line and column", "[study]") {
  try {
    study::parse_study("name = \"x\"\n[plant]\nm1 = = 3\n", "broken.toml");
    FAIL("syntax error accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.field(), Catch::StartsWith("broken.toml:3:"));
    CHECK_THAT(e.what(), Catch::Contains("TOML syntax error"));
  }
  try {
    study::parse_study("[plant]\nm1 = 1.0\n[plant]\nm2 = 2.0\n", "twice.toml");  // a table defined twice
    FAIL("redefined table accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.field(), Catch::StartsWith("twice.toml:3:"));
  }
  CHECK_NOTHROW(study::parse_study("name = \"x\"\n[plant]\nm1 = 3\n", "fine.toml"));
}

TEST_CASE("a missing or unreadable file is an IoError, not bad input", "[study]") {
  CHECK_THROWS_AS(study::load_study("/nonexistent/afsmc/study.toml"), IoError);
  CHECK_THROWS_AS(study::load_study(AFSMC_SOURCE_DIR "/configs"), IoError);  // a directory
  CHECK_NOTHROW(study::load_study(AFSMC_SOURCE_DIR "/configs/default.toml"));
  CHECK(study::load_study_or_default("") == study::default_study());
}

TEST_CASE("omitted keys keep the documented default", "[study]") {
  const study::Study empty = study::parse_study("", "empty.toml");
  CHECK(empty == study::default_study());
  const study::Study one = study::parse_study("[controller.switching]\nK = [1, 2, 3]\n", "k.toml");
  study::Study expected = study::default_study();
  expected.controller.switching.K = {1.0, 2.0, 3.0};
  CHECK(one == expected);
  // A [[scenarios]] entry starts from the Scenario defaults (the Section 4 constant case).
  const study::Study s = study::parse_study("[monte_carlo]\nscenario = \"c\"\n[[scenarios]]\nname = \"c\"\n", "s.toml");
  REQUIRE(s.scenarios.size() == 1);
  sim::Scenario want = study::default_study().scenarios[0];
  want.name = std::string{"c"};  // move-assigned: GCC 12 misreports -Wrestrict on assigning a short literal
  want.description.clear();
  expected = study::default_study();
  expected.scenarios = {want};
  expected.monte_carlo.scenario = std::string{"c"};
  CHECK(s == expected);
}
