#pragma once
// Worst-case search over the proof region: Ipopt multi-start per cell of s, every optimum re-evaluated in
// plain double, against a sampling baseline with the same number of function evaluations.
//
// Cells: a cell fixes the sign σ_i of every s_i (σ_i s_i ≥ δ keeps sign(s) constant) and, for sat/tanh
// switching, whether each |s_i| lies inside (δ ≤ |s_i| ≤ φ_i) or outside (|s_i| ≥ φ_i) the boundary
// layer, so that sat(s/φ) is smooth in each cell too. When the region asks for the outside of the
// boundary layer only, the cells with every |s_i| inside are left out.
#include <array>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "proofs/closed_loop.hpp"
#include "proofs/ipopt_problem.hpp"
#include "proofs/search_ledger.hpp"

namespace afsmc::proofs {

enum class Band { Any, Inner, Outer };  // |s_i| ≥ δ; δ ≤ |s_i| ≤ φ_i; |s_i| ≥ φ_i
struct Cell {
  std::array<int, 3> sign{1, 1, 1};
  std::array<Band, 3> band{Band::Any, Band::Any, Band::Any};
};
std::vector<Cell> search_cells(const ProofSystem& sys);
std::string to_string(const Cell& c);
// Bounds of s_i in a cell.
void cell_bounds(const ProofSystem& sys, const Cell& c, std::array<double, 3>& lo, std::array<double, 3>& hi);
// The union of the cells: every |s_i| ≥ δ (up to `slack`) and, if asked, some |s_i| ≥ φ_i.
bool in_search_domain(const ProofSystem& sys, const Vec3<double>& s, double slack = 0.0);
// What the search domain is, in words, for the evidence.
std::string describe_domain(const ProofSystem& sys);

// s = ė + λ(e, ė)∘e at a point (the controller's λ).
template <class T>
Vec3<T> sliding_variable(const ProofSystem& sys, const RegionPoint<T>& x) {
  return control::sliding_surface(x.e, x.ed, control::controller_lambda(sys.controller, x.e, x.ed));
}

// The constraint vector g of an objective: s (three entries bounded by the cell, only when per_cell), then
// the objective's own constraints; own_constraint(per_cell, j) is the index of the j-th of those.
inline constexpr VariableBlock kCellConstraints{0, 3};
constexpr int own_constraint(bool per_cell, int j) { return (per_cell ? kCellConstraints.size : 0) + j; }

// An objective over the region variables (proofs/region_point.hpp), plus optional extra variables.
struct Objective {
  std::string name;
  Sense sense = Sense::Maximize;
  bool per_cell = true;
  std::vector<double> extra_lo, extra_hi;  // bounds of the extra variables
  std::vector<double> g_lo, g_hi;          // bounds of the objective's own constraints
  SmoothFunctionOn<AutoDiff> ad;
  SmoothFunctionOn<NarrowAutoDiff> ad_narrow;  // optional, the same function (SmoothProblem::evaluate_narrow)
  // Plain double, on the 22 region variables only: the re-evaluation of every optimum and the sampling
  // baseline. For norm objectives this is the exact norm (SVD), not the bilinear form the optimiser used.
  std::function<bool(const std::vector<double>&, double&, std::vector<double>&)> exact;
  std::function<void(Rng&, std::vector<double>&)> extra_start;  // fills the extras of a start
  // Every number the functions depend on beyond the system (the constants of earlier searches): with the
  // name, sense and gain K, what identifies the search in a SearchLedger.
  std::vector<double> inputs;

  int extras() const { return static_cast<int>(extra_lo.size()); }
  int own_constraints() const { return static_cast<int>(g_lo.size()); }
};

// Both functions from one generic lambda f(x, value, g) (objectives without extras).
template <class F>
void set_functions(Objective& o, F f) {
  o.ad = [f](const std::vector<AutoDiff>& x, AutoDiff& v, std::vector<AutoDiff>& g) { return f(x, v, g); };
  o.ad_narrow = [f](const std::vector<NarrowAutoDiff>& x, NarrowAutoDiff& v, std::vector<NarrowAutoDiff>& g) {
    return f(x, v, g);
  };
  o.exact = [f](const std::vector<double>& x, double& v, std::vector<double>& g) { return f(x, v, g); };
}

struct SearchSettings {
  int starts = 8;  // per orthant of s (spread over its boundary-layer bands, at least one each)
  std::uint64_t seed = 11;
  SolverOptions solver;
  std::size_t min_samples = 0;  // the baseline uses max(Ipopt's evaluations, this) points
  int retries = 4;  // re-solves of a start that did not converge: from its end with BFGS, then SR1; from a new
                    // draw with BFGS, then SR1 (search.cpp)
  std::function<void(const std::string&)> progress;  // called per finished cell; may be empty
  ProgressFn counted;              // called per finished cell with the objective's starts done / total; may be empty
  int workers = 0;                 // worker processes for the cells (common/process_pool.hpp): 0 one per core, 1 none
  SearchLedger* ledger = nullptr;  // a chain shared by shards in rounds (search_ledger.hpp); null: every cell here
};

// The search settings a study's [proof] section gives (starts, seed, Ipopt's limits and KKT system); no
// progress callbacks, one worker per core.
SearchSettings search_settings(const ProofConfig& config);

struct SearchOutcome {
  double ipopt_best = std::numeric_limits<double>::quiet_NaN();  // re-evaluated in double
  double sampling_best = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> ipopt_point, sampling_point;  // region variables
  std::string ipopt_cell;
  std::size_t ipopt_evaluations = 0, sampling_evaluations = 0;
  std::size_t sampling_in_domain = 0, sampling_not_evaluable = 0;
  // converged_runs: starts whose last attempt converged AND re-evaluated in double finite and feasible;
  // rejected_optima: the other starts
  std::size_t solver_runs = 0, converged_runs = 0, rejected_optima = 0, retries = 0;
  std::map<std::string, std::size_t> status_counts;
  std::size_t cells = 0;
  bool maximize = true;
  bool pending = false;  // with a SearchLedger: cells missing, nothing else set

  bool ipopt_found() const { return !ipopt_point.empty(); }
  bool sampling_found() const { return !sampling_point.empty(); }
  bool all_converged() const { return solver_runs > 0 && converged_runs == solver_runs; }
  bool found() const { return ipopt_found() || sampling_found(); }
  // The worse of the two (in the objective's sense) and where.
  bool best_from_ipopt() const;
  double best() const;
  const std::vector<double>& best_point() const;
  std::vector<std::string> status_lines() const;
};

SearchOutcome worst_case_search(const ProofSystem& sys, const Objective& obj, const SearchSettings& s);

// The searches of several objectives of one sense as one: the best of each side (Ipopt, sampling) with its
// point and cell, the counts summed. For a sup of a max of functions, e.g. max_i |d_i| as max over (i, ±).
// Pending (and nothing found) when a part is.
SearchOutcome merge_outcomes(const std::vector<SearchOutcome>& parts);

// The Ipopt problem of one objective in one cell (cell ignored when the objective is not per cell).
SmoothProblem make_problem(const ProofSystem& sys, const Objective& obj, const Cell& cell);
// A start of that problem: draw_in_cell plus the objective's extra variables.
std::vector<double> draw_start(const ProofSystem& sys, const Objective& obj, const Cell& cell, Rng& rng);

// A start in a cell: region variables drawn uniformly, then (e_i, ė_i) redrawn per joint so that s_i lies
// in the cell's band (bisection on ė_i); left as drawn when no such pair is found.
std::vector<double> draw_in_cell(const ProofSystem& sys, const Cell& c, Rng& rng);

}  // namespace afsmc::proofs
