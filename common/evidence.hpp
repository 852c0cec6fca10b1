#pragma once
// Structured evidence: what every check returns. Reports and the gate only render and judge this.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace afsmc {

enum class Verdict { Pass, Fail, Inconclusive };

const char* to_string(Verdict v);
// Worst of several verdicts: FAIL beats INCONCLUSIVE beats PASS.
Verdict combine(Verdict a, Verdict b);

struct Evidence {
  std::string id;           // e.g. "model.symmetry", "O10.adequacy"
  std::string equation;     // the equation or figure it checks, e.g. "eq. (10)"
  std::string claim;        // one sentence: what must hold
  Verdict verdict = Verdict::Inconclusive;  // fail closed: a check that never set it did not run
  std::string region;       // the region or input it covers
  std::size_t samples = 0;  // points evaluated
  std::size_t solver_runs = 0;
  std::string worst_label;  // what `worst` measures, e.g. "max |M - M^T| (relative)"
  double worst = 0.0;       // the worst value found (NaN when nothing was evaluated)
  double tolerance = 0.0;   // the threshold `worst` is judged against
  std::map<std::string, std::vector<double>> counterexample;  // the state at `worst`, named parts
  std::optional<std::uint64_t> seed;
  std::vector<std::string> solver_status;
  std::map<std::string, double> figures;  // further named numbers
  std::vector<std::string> notes;         // short findings, in order
};

// A fresh, fail-closed (INCONCLUSIVE) piece of evidence for one check.
Evidence make_evidence(std::string id, std::string equation, std::string claim);

// The verdict of a worst value against a tolerance, failing closed on NaN or on nothing evaluated.
// `larger_is_worse`: FAIL when worst > tolerance (residuals); otherwise FAIL when worst < tolerance.
Verdict judge(double worst, double tolerance, std::size_t samples, bool larger_is_worse = true);

Verdict overall(const std::vector<Evidence>& ev);

}  // namespace afsmc
