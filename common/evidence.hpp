#pragma once
// Structured evidence: what every check returns. Reports and the gate only render and judge this.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/enum_names.hpp"
#include "common/paper_item.hpp"

namespace afsmc {

enum class Verdict { Pass, Fail, Inconclusive };

// How a verdict was obtained, strongest first. A report may write "proof", "proven" or "covers" only
// for Certified evidence.
//   Certified  a sound bound over the whole stated region (interval enclosures, every box closed)
//   Searched   local optimisation (Ipopt multi-start) plus sampling found no violation
//   Sampled    random or grid points only
//   Simulated  one or more closed-loop runs (a statement about those trajectories only)
//   Identity   an algebraic identity checked pointwise to a tolerance
//   Fact       plain arithmetic on the configuration (e.g. a sum of Table 1 masses)
enum class Strength { Certified, Searched, Sampled, Simulated, Identity, Fact };

// The names results.json and the reports write, and read back.
inline constexpr EnumNames<Verdict, 3> kVerdictNames{
    {{Verdict::Pass, "PASS"}, {Verdict::Fail, "FAIL"}, {Verdict::Inconclusive, "INCONCLUSIVE"}}};
inline constexpr EnumNames<Strength, 6> kStrengthNames{{{Strength::Certified, "certified"},
                                                        {Strength::Searched, "searched"},
                                                        {Strength::Sampled, "sampled"},
                                                        {Strength::Simulated, "simulated"},
                                                        {Strength::Identity, "identity"},
                                                        {Strength::Fact, "fact"}}};

// An unknown value fails closed (INCONCLUSIVE) or claims no more than sampling.
inline const char* to_string(Verdict v) { return name_in(kVerdictNames, v, "INCONCLUSIVE"); }
inline const char* to_string(Strength s) { return name_in(kStrengthNames, s, "sampled"); }
// The weakest of several strengths (a conclusion is as strong as its weakest support).
Strength weakest(Strength a, Strength b);
// Worst of several verdicts: FAIL beats INCONCLUSIVE beats PASS.
Verdict combine(Verdict a, Verdict b);

struct Evidence {
  std::string id;                           // e.g. "model.symmetry", "O10.adequacy"
  std::string equation;                     // the equation or figure it checks, for people, e.g. "eq. (10)"
  PaperItems paper_items;                   // the paper's items it checks, as data (the traceability reads these)
  std::string claim;                        // one sentence: what must hold
  Verdict verdict = Verdict::Inconclusive;  // fail closed: a check that never set it did not run
  Strength strength = Strength::Sampled;    // how the verdict was obtained (see Strength)
  std::string region;                       // the region or input it covers
  std::size_t samples = 0;                  // points evaluated
  std::size_t solver_runs = 0;
  std::string worst_label;                                    // what `worst` measures, e.g. "max |M - M^T| (relative)"
  double worst = 0.0;                                         // the worst value found (NaN when nothing was evaluated)
  double tolerance = 0.0;                                     // the threshold `worst` is judged against
  std::map<std::string, std::vector<double>> counterexample;  // the state at `worst`, named parts
  std::optional<std::uint64_t> seed;
  std::vector<std::string> solver_status;
  std::map<std::string, double> figures;  // further named numbers
  std::vector<std::string> notes;         // short findings, in order
};

// A fresh, fail-closed (INCONCLUSIVE) piece of evidence for one check.
Evidence make_evidence(std::string id, std::string equation, PaperItems paper_items, std::string claim);

// The verdict of a worst value against a tolerance, failing closed on NaN or on nothing evaluated.
// `larger_is_worse`: FAIL when worst > tolerance (residuals); otherwise FAIL when worst < tolerance.
Verdict judge(double worst, double tolerance, std::size_t samples, bool larger_is_worse = true);

Verdict overall(const std::vector<Evidence>& ev);

}  // namespace afsmc
