#pragma once
// The CI gate: judges the evidence of a collected result (and, optionally, its metrics against a
// baseline); gate_text.hpp renders the verdict as JUnit XML and as a Markdown summary for a pull-request
// comment. It computes nothing: every verdict comes from the evidence the components returned.
//
// Test cases (one per line of the verdict summary), from the gating groups only (collect.hpp):
//   suite "model"        one case per structural check of the plant and of the nominal model
//   suite "obligations"  one case per obligation (O5 ... O10; its evidence "O9.beta1", "O9.bound", ... combined)
//   suite "properties"   one case per property group = layer (P.model, P.fuzzy, P.law, P.loop, P.numerics)
//   suite "scenarios"    one case per scenario of the controller under test
//   suite "monte_carlo"  one case
//   suite "certificates" one case per required certificate ([gate] require_certified: PASS only when
//                        certified) and per other certificate that PASSed or FAILed (certificates_text.hpp)
//   suite "baseline"     one case per baseline metric (only with a baseline)
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "gate/baseline.hpp"

namespace afsmc::gate {

struct GateCase {
  std::string suite;
  std::string name;
  Verdict verdict = Verdict::Inconclusive;
  std::string figure;    // the key figure of its worst evidence (or the metric comparison)
  std::string details;   // every evidence in full (JUnit body)
  std::string anchor;    // the section of stability.md that shows it ("" for baseline cases)
  std::string strength;  // how its evidence was obtained: "searched (3)", "identity (1), sampled (2)", ...
  std::string scope;     // what it covers: the study's region, a scenario, the model box, a baseline
};

// The cases of the gating groups, in report order (no baseline cases).
std::vector<GateCase> gate_cases(const campaign::Results& r);

// The case a piece of evidence belongs to within its group: obligations by the id's first component
// ("O9.beta1" -> "O9"); properties by the id without its last component ("property.model.symmetry" ->
// "property.model"); every other group one case per evidence (the id, prefixed by the group's role).
std::string case_name(const std::string& group_key, const std::string& evidence_id);

struct GateOptions {
  bool allow_inconclusive = false;
  const Baseline* baseline = nullptr;
};

struct GateOutcome {
  std::vector<GateCase> cases;  // evidence cases, then baseline cases
  bool allow_inconclusive = false;
  bool has_baseline = false;
  int passed = 0, failed = 0, inconclusive = 0;
  // PASS: no FAIL and (no INCONCLUSIVE or allowed).
  bool pass() const { return failed == 0 && (allow_inconclusive || inconclusive == 0); }
  int exit_code() const { return pass() ? 0 : 1; }
};

GateOutcome judge_gate(const campaign::Results& r, const GateOptions& o);
// The gate's verdict on the results alone (no baseline, INCONCLUSIVE not allowed): what the report's headline
// and results.json state, so that they say what `afsmc gate` decides (cases decided by certificates, the printed
// (9) superseded by the certified corrected argument).
Verdict gate_verdict(const campaign::Results& r);
// One more case judged outside the evidence (the proof logs' re-check), counted like the others.
void add_case(GateOutcome& g, GateCase c);

}  // namespace afsmc::gate
