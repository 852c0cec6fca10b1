#include "proofs/search.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/bits_hex.hpp"
#include "common/enum_names.hpp"
#include "common/process_pool.hpp"

namespace afsmc::proofs {

namespace {

bool uses_bands(const ProofSystem& sys) { return sys.controller.switching.kind != control::Switching::Sign; }

constexpr EnumNames<Band, 3> kBandNames{{{Band::Any, ""}, {Band::Inner, "in"}, {Band::Outer, "out"}}};
static_assert(names_in_order(kBandNames));

// s from the constraint vector of a per-cell objective.
Vec3<double> cell_s(const std::vector<double>& g) {
  return {g[kCellConstraints[0]], g[kCellConstraints[1]], g[kCellConstraints[2]]};
}

// The feasible set of one problem: the cell's bounds on s, then the objective's own.
void problem_constraint_bounds(const ProofSystem& sys, const Objective& o, const Cell* cell, std::vector<double>& lo,
                               std::vector<double>& hi) {
  lo.clear();
  hi.clear();
  if (o.per_cell) {
    std::array<double, 3> l{}, h{};
    cell_bounds(sys, *cell, l, h);
    for (int i = 0; i < 3; ++i) {
      lo.push_back(l[i]);
      hi.push_back(h[i]);
    }
  }
  lo.insert(lo.end(), o.g_lo.begin(), o.g_lo.end());
  hi.insert(hi.end(), o.g_hi.begin(), o.g_hi.end());
}

// Own constraints hold in double (relative slack for the optimiser's bound relaxation).
bool own_constraints_hold(const Objective& o, const std::vector<double>& g, std::size_t offset) {
  for (int j = 0; j < o.own_constraints(); ++j) {
    const double v = g[offset + j];
    const double slack = 1e-7 * std::max(1.0, std::abs(v));
    if (!std::isfinite(v) || v < o.g_lo[j] - slack || v > o.g_hi[j] + slack) return false;
  }
  return true;
}

bool better(bool maximize, double a, double b) { return maximize ? a > b : a < b; }

}  // namespace

SearchSettings search_settings(const ProofConfig& config) {
  SearchSettings s;
  s.starts = config.starts;
  s.seed = config.seed;
  s.solver.max_iterations = config.max_iterations;
  s.solver.tolerance = config.tolerance;
  s.solver.extended_quasi_newton_system = config.extended_quasi_newton_system;
  return s;
}

std::vector<Cell> search_cells(const ProofSystem& sys) {
  std::vector<Cell> cells;
  const bool bands = uses_bands(sys);
  for (int orth = 0; orth < 8; ++orth) {
    Cell base;
    for (int i = 0; i < 3; ++i) base.sign[i] = (orth >> i) & 1 ? -1 : 1;
    if (!bands) {
      cells.push_back(base);
      continue;
    }
    for (int pat = 0; pat < 8; ++pat) {
      if (pat == 0 && sys.region.outside_boundary_layer) continue;  // every |s_i| inside: not checked
      Cell c = base;
      for (int i = 0; i < 3; ++i) c.band[i] = (pat >> i) & 1 ? Band::Outer : Band::Inner;
      cells.push_back(c);
    }
  }
  return cells;
}

std::string to_string(const Cell& c) {
  std::string s = "s signs ";
  for (int i = 0; i < 3; ++i) s += c.sign[i] > 0 ? '+' : '-';
  if (c.band[0] != Band::Any) {
    s += " bands";
    for (int i = 0; i < 3; ++i) s += std::string(" ") + name_in(kBandNames, c.band[i], "");
  }
  return s;
}

void cell_bounds(const ProofSystem& sys, const Cell& c, std::array<double, 3>& lo, std::array<double, 3>& hi) {
  const double delta = sys.config.orthant_margin;
  const double inf = 1e19;  // Ipopt's infinity
  for (int i = 0; i < 3; ++i) {
    const double phi = sys.controller.switching.phi[i];
    double a = delta, b = inf;  // bounds of σ_i s_i
    if (c.band[i] == Band::Inner) b = std::max(phi, delta);
    if (c.band[i] == Band::Outer) a = std::max(phi, delta);
    if (c.sign[i] > 0) {
      lo[i] = a;
      hi[i] = b;
    } else {
      lo[i] = -b;
      hi[i] = -a;
    }
  }
}

bool in_search_domain(const ProofSystem& sys, const Vec3<double>& s, double slack) {
  const double delta = sys.config.orthant_margin;
  bool outside = false;
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(s[i]) >= delta - slack)) return false;
    if (std::abs(s[i]) >= sys.controller.switching.phi[i] - slack) outside = true;
  }
  if (uses_bands(sys) && sys.region.outside_boundary_layer) return outside;
  return true;
}

std::string describe_domain(const ProofSystem& sys) {
  std::ostringstream o;
  o << "every |s_i| >= " << sys.config.orthant_margin;
  if (uses_bands(sys) && sys.region.outside_boundary_layer) {
    o << ", outside the boundary layer (|s_i| >= phi_i for some i, phi = [" << sys.controller.switching.phi[0] << ", "
      << sys.controller.switching.phi[1] << ", " << sys.controller.switching.phi[2] << "])";
  }
  return o.str();
}

std::vector<double> draw_in_cell(const ProofSystem& sys, const Cell& c, Rng& rng) {
  std::vector<double> lo, hi;
  region_bounds(sys.region, lo, hi);
  std::vector<double> x(kRegionVariables);
  for (int k = 0; k < kRegionVariables; ++k) x[k] = rng.uniform(lo[k], hi[k]);
  std::array<double, 3> slo{}, shi{};
  cell_bounds(sys, c, slo, shi);
  const auto& r = sys.region;
  for (int i = 0; i < 3; ++i) {
    // s_i(e_i, ė_i) with the other joints' values irrelevant (λ_i depends on e_i, ė_i only).
    auto s_of = [&](double e, double ed) {
      RegionPoint<double> p = unpack_point(x);
      p.e[i] = e;
      p.ed[i] = ed;
      return sliding_variable(sys, p)[i];
    };
    for (int attempt = 0; attempt < 64; ++attempt) {
      const double e = rng.uniform(-r.e_max[i], r.e_max[i]);
      const double reach = r.ed_max[i] + 20.0 * r.e_max[i];
      const double target = rng.uniform(std::max(slo[i], -reach), std::min(shi[i], reach));
      double a = -r.ed_max[i], b = r.ed_max[i];
      double fa = s_of(e, a) - target, fb = s_of(e, b) - target;
      if (!(fa <= 0 && fb >= 0) && !(fa >= 0 && fb <= 0)) continue;
      for (int it = 0; it < 80; ++it) {
        const double m = 0.5 * (a + b);
        const double fm = s_of(e, m) - target;
        if ((fm <= 0) == (fa <= 0)) {
          a = m;
          fa = fm;
        } else {
          b = m;
        }
      }
      const double ed = 0.5 * (a + b);
      const double s = s_of(e, ed);
      if (s >= slo[i] && s <= shi[i]) {
        x[block::e[i]] = e;
        x[block::ed[i]] = ed;
        break;
      }
    }
  }
  return x;
}

bool SearchOutcome::best_from_ipopt() const {
  if (!ipopt_found()) return false;
  if (!sampling_found()) return true;
  return !better(maximize, sampling_best, ipopt_best);
}
double SearchOutcome::best() const {
  if (!found()) return std::numeric_limits<double>::quiet_NaN();
  return best_from_ipopt() ? ipopt_best : sampling_best;
}
const std::vector<double>& SearchOutcome::best_point() const {
  return best_from_ipopt() ? ipopt_point : sampling_point;
}
std::vector<std::string> SearchOutcome::status_lines() const {
  std::vector<std::string> lines;
  for (const auto& [name, count] : status_counts) lines.push_back(name + ": " + std::to_string(count));
  return lines;
}

SearchOutcome merge_outcomes(const std::vector<SearchOutcome>& parts) {
  SearchOutcome out;
  if (!parts.empty()) out.maximize = parts.front().maximize;
  if (std::any_of(parts.begin(), parts.end(), [](const SearchOutcome& p) { return p.pending; })) {
    out.pending = true;  // the best of the known parts is not the sup: nothing found yet
    return out;
  }
  for (const SearchOutcome& p : parts) {
    if (p.ipopt_found() && (!out.ipopt_found() || better(out.maximize, p.ipopt_best, out.ipopt_best))) {
      out.ipopt_best = p.ipopt_best;
      out.ipopt_point = p.ipopt_point;
      out.ipopt_cell = p.ipopt_cell;
    }
    if (p.sampling_found() && (!out.sampling_found() || better(out.maximize, p.sampling_best, out.sampling_best))) {
      out.sampling_best = p.sampling_best;
      out.sampling_point = p.sampling_point;
    }
    out.ipopt_evaluations += p.ipopt_evaluations;
    out.sampling_evaluations += p.sampling_evaluations;
    out.sampling_in_domain += p.sampling_in_domain;
    out.sampling_not_evaluable += p.sampling_not_evaluable;
    out.solver_runs += p.solver_runs;
    out.converged_runs += p.converged_runs;
    out.rejected_optima += p.rejected_optima;
    out.retries += p.retries;
    out.cells += p.cells;
    for (const auto& [name, count] : p.status_counts) out.status_counts[name] += count;
  }
  return out;
}

SmoothProblem make_problem(const ProofSystem& sys, const Objective& obj, const Cell& cell) {
  SmoothProblem p;
  region_bounds(sys.region, p.x_lower, p.x_upper);
  p.x_lower.insert(p.x_lower.end(), obj.extra_lo.begin(), obj.extra_lo.end());
  p.x_upper.insert(p.x_upper.end(), obj.extra_hi.begin(), obj.extra_hi.end());
  p.sense = obj.sense;
  p.evaluate = obj.ad;
  p.evaluate_narrow = obj.ad_narrow;
  problem_constraint_bounds(sys, obj, obj.per_cell ? &cell : nullptr, p.g_lower, p.g_upper);
  return p;
}

std::vector<double> draw_start(const ProofSystem& sys, const Objective& obj, const Cell& cell, Rng& rng) {
  std::vector<double> x0 = draw_in_cell(sys, obj.per_cell ? cell : Cell{}, rng);
  x0.resize(kRegionVariables + obj.extras(), 0.0);
  if (obj.extra_start) obj.extra_start(rng, x0);
  return x0;
}

namespace {

// The Ipopt side of one start of a cell: its end point (and its retries') re-evaluated in plain double, on
// the region variables, with the exact function; a feasible one is a candidate whether or not Ipopt
// converged there. Calls no progress callback (it may run in a worker process, where a callback's lock may
// be held). Each start has a seeded stream of its own, so the starts of a cell are independent.
SearchOutcome search_start(const ProofSystem& sys, const Objective& obj, const SearchSettings& st, SmoothProblem p,
                           const Cell& cell, std::size_t ci, int k) {
  SearchOutcome out;
  out.maximize = obj.sense == Sense::Maximize;
  const std::size_t offset = static_cast<std::size_t>(own_constraint(obj.per_cell, 0));
  problem_constraint_bounds(sys, obj, obj.per_cell ? &cell : nullptr, p.g_lower, p.g_upper);
  auto consider = [&](const SolveResult& r) {
    std::vector<double> xr(r.x.begin(), r.x.begin() + kRegionVariables);
    double f = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> g(offset + obj.own_constraints(), 0.0);
    const bool ok = obj.exact(xr, f, g) && std::isfinite(f);
    bool feasible = ok && own_constraints_hold(obj, g, offset);
    if (feasible && obj.per_cell) feasible = in_search_domain(sys, cell_s(g), 1e-7);
    if (!feasible) return false;
    if (!out.ipopt_found() || better(out.maximize, f, out.ipopt_best)) {
      out.ipopt_best = f;
      out.ipopt_point = xr;
      out.ipopt_cell = obj.per_cell ? to_string(cell) : "region";
    }
    return true;
  };
  Rng rng(derive_seed(st.seed, ci * 1000 + static_cast<std::size_t>(k)));
  SolveResult r = solve(p, draw_start(sys, obj, cell, rng), st.solver);
  ++out.solver_runs;
  ++out.status_counts[to_string(r.status)];
  out.ipopt_evaluations += r.evaluations;
  bool usable = consider(r);
  // A start that did not converge is retried from where it stopped, with the quasi-Newton memory reset (BFGS),
  // then with the other update (SR1: BFGS cannot learn a direction of zero curvature, ipopt_problem.hpp), then
  // from a fresh draw of the same seeded stream with each; it counts as converged when its last attempt does.
  std::vector<double> fresh;
  for (int retry = 0; retry < st.retries && !(converged(r.status) && usable); ++retry) {
    if (retry == 2) fresh = draw_start(sys, obj, cell, rng);
    const std::vector<double> x1 = retry < 2 ? r.x : fresh;
    SolverOptions options = st.solver;
    options.sr1_update = retry % 2 == 1;
    r = solve(p, x1, options);
    ++out.retries;
    ++out.status_counts[std::string(options.sr1_update ? "retry sr1: " : "retry: ") + to_string(r.status)];
    out.ipopt_evaluations += r.evaluations;
    usable = consider(r);
  }
  if (converged(r.status) && usable) ++out.converged_runs;
  else ++out.rejected_optima;
  return out;
}

// Every start of a cell, merged in start order (merge_outcomes keeps the first best: the outcome of one
// pass over the starts, whether they run together or as separate ledger entries).
SearchOutcome search_cell(const ProofSystem& sys, const Objective& obj, const SearchSettings& st,
                          const SmoothProblem& p, const Cell& cell, std::size_t ci, int starts_here) {
  std::vector<SearchOutcome> starts;
  for (int k = 0; k < starts_here; ++k) starts.push_back(search_start(sys, obj, st, p, cell, ci, k));
  SearchOutcome out = merge_outcomes(starts);
  out.maximize = obj.sense == Sense::Maximize;
  return out;
}

// A cell's outcome as bytes (from a worker process) and back; the doubles travel bit for bit.
std::string cell_bytes(const SearchOutcome& o) {
  ByteWriter w;
  w.f64(o.ipopt_best);
  w.f64s(o.ipopt_point);
  w.str(o.ipopt_cell);
  for (std::size_t v : {o.ipopt_evaluations, o.solver_runs, o.converged_runs, o.rejected_optima, o.retries}) w.u64(v);
  w.u64(o.status_counts.size());
  for (const auto& [name, count] : o.status_counts) {
    w.str(name);
    w.u64(count);
  }
  return w.bytes();
}
SearchOutcome cell_from_bytes(const std::string& b, bool maximize) {
  ByteReader r(b);
  SearchOutcome o;
  o.maximize = maximize;
  o.ipopt_best = r.f64();
  o.ipopt_point = r.f64s();
  o.ipopt_cell = r.str();
  for (std::size_t* v : {&o.ipopt_evaluations, &o.solver_runs, &o.converged_runs, &o.rejected_optima, &o.retries})
    *v = r.u64();
  const std::uint64_t n = r.u64();
  for (std::uint64_t k = 0; k < n; ++k) {
    std::string name = r.str();
    o.status_counts[name] = r.u64();
  }
  if (!r.at_end()) throw std::runtime_error("worst_case_search: a cell's result has trailing bytes");
  return o;
}

// What identifies a search in a ledger (search_ledger.hpp): the region, the plant and the settings are
// the campaign's and the same for every search of it.
std::string search_key(const ProofSystem& sys, const Objective& obj) {
  std::string k = obj.name + (obj.sense == Sense::Maximize ? " | max | K" : " | min | K");
  for (int i = 0; i < 3; ++i) k.append(" ").append(bits_hex(sys.controller.switching.K[i]));
  k.append(" | inputs");
  for (double v : obj.inputs) k.append(" ").append(bits_hex(v));
  return k;
}

// A unit of a search's work: one start of a cell, or (start −1) every start of it.
struct Work {
  std::size_t cell = 0;
  int start = -1;
};

// The starts of a search from the ledger: true with every outcome in `per_start` (in `starts`' order) when
// all are known; else false (the search is pending) after computing the missing starts this shard owns,
// unless the inputs come from a pending search.
template <class Compute>
bool from_ledger(SearchLedger& ledger, const ProofSystem& sys, const Objective& obj, const std::vector<Work>& starts,
                 std::vector<SearchOutcome>& per_start, Compute compute) {
  const bool maximize = obj.sense == Sense::Maximize;
  const bool tainted =
      ledger.pending() > 0 && std::any_of(obj.inputs.begin(), obj.inputs.end(), [](double v) { return std::isnan(v); });
  const std::string key = search_key(sys, obj);
  auto start_key = [&](const Work& w) {
    return key + " # cell " + std::to_string(w.cell) + " start " + std::to_string(w.start);
  };
  std::vector<std::size_t> missing;
  per_start.assign(starts.size(), SearchOutcome{});
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (const std::string* b = ledger.find(start_key(starts[i]))) per_start[i] = cell_from_bytes(*b, maximize);
    else missing.push_back(i);
  }
  if (missing.empty()) return true;
  ledger.mark_pending();
  if (tainted) return false;
  std::vector<Work> mine;
  for (std::size_t i : missing)
    if (ledger.owns_next_missing()) mine.push_back(starts[i]);
  std::vector<std::string> bytes = compute(mine);
  for (std::size_t j = 0; j < mine.size(); ++j) ledger.record(start_key(mine[j]), std::move(bytes[j]));
  return false;
}

// Starts per cell: each orthant gets `starts`, spread over its band patterns (at least one each).
std::vector<int> starts_per_cell(const Objective& obj, std::size_t cells, int starts) {
  const std::size_t per_orthant = obj.per_cell ? cells / 8 : 1;
  const int orthant_starts = std::max<int>(starts, static_cast<int>(per_orthant));
  std::vector<int> starts_in(cells);
  for (std::size_t ci = 0; ci < cells; ++ci) {
    const std::size_t pattern = obj.per_cell ? ci % per_orthant : 0;
    starts_in[ci] = orthant_starts / static_cast<int>(per_orthant) +
                    (static_cast<int>(pattern) < orthant_starts % static_cast<int>(per_orthant));
  }
  return starts_in;
}

// One search's cells and the work on them in worker processes (Ipopt is not thread-safe), merged in cell
// and start order: the outcome is the one of the sequential pass whatever the number of workers
// (tests/test_proofs_obligations.cpp) and whether a cell's starts run together or as separate ledger entries.
struct CellSearch {
  const ProofSystem& sys;
  const Objective& obj;
  const SearchSettings& st;
  std::vector<Cell> cells;
  SmoothProblem p;
  std::vector<int> starts_in;
  std::size_t total_starts = 0, done_starts = 0;
  std::string stage;

  CellSearch(const ProofSystem& s, const Objective& o, const SearchSettings& settings)
      : sys(s),
        obj(o),
        st(settings),
        cells(o.per_cell ? search_cells(s) : std::vector<Cell>{Cell{}}),
        p(make_problem(s, o, cells[0])),
        starts_in(starts_per_cell(o, cells.size(), settings.starts)),
        stage(o.name + " (" + std::to_string(cells.size()) + " cells)") {
    for (int n : starts_in) total_starts += static_cast<std::size_t>(n);
  }

  void done(const Work& w) {
    const std::size_t ci = w.cell;
    if (st.progress) st.progress(obj.name + ": " + (obj.per_cell ? to_string(cells[ci]) : std::string("region")));
    done_starts += w.start < 0 ? static_cast<std::size_t>(starts_in[ci]) : 1;
    if (st.counted) st.counted(stage, "starts", done_starts, total_starts);
  }
  SearchOutcome run(const Work& w) const {
    return w.start < 0 ? search_cell(sys, obj, st, p, cells[w.cell], w.cell, starts_in[w.cell])
                       : search_start(sys, obj, st, p, cells[w.cell], w.cell, w.start);
  }
  // The work `which`, computed; its outcomes in that order.
  std::vector<SearchOutcome> compute(const std::vector<Work>& which) {
    std::vector<SearchOutcome> out(which.size());
    const int workers = worker_count(st.workers);
    if (workers <= 1 || which.size() <= 1) {
      for (std::size_t j = 0; j < which.size(); ++j) {
        out[j] = run(which[j]);
        done(which[j]);
      }
    } else {
      const std::vector<std::string> parts = run_in_processes(
          which.size(), workers, [&](std::size_t j) { return cell_bytes(run(which[j])); },
          [&](std::size_t j) { done(which[j]); });
      for (std::size_t j = 0; j < which.size(); ++j) out[j] = cell_from_bytes(parts[j], obj.sense == Sense::Maximize);
    }
    return out;
  }
};

// Shared by N shards: every start of every cell is a ledger entry of its own, merged per cell; false (the
// search is pending) while a start is missing.
bool per_cell_from_ledger(CellSearch& search, std::vector<SearchOutcome>& per_cell) {
  const bool maximize = search.obj.sense == Sense::Maximize;
  std::vector<Work> starts;
  for (std::size_t ci = 0; ci < search.cells.size(); ++ci)
    for (int k = 0; k < search.starts_in[ci]; ++k) starts.push_back(Work{ci, k});
  std::vector<SearchOutcome> per_start;
  if (!from_ledger(*search.st.ledger, search.sys, search.obj, starts, per_start, [&](const std::vector<Work>& which) {
        std::vector<std::string> bytes;
        for (const SearchOutcome& o : search.compute(which)) bytes.push_back(cell_bytes(o));
        return bytes;
      }))
    return false;
  per_cell.resize(search.cells.size());
  for (std::size_t ci = 0, i = 0; ci < search.cells.size(); ++ci) {
    const std::vector<SearchOutcome> of_cell(per_start.begin() + static_cast<std::ptrdiff_t>(i),
                                             per_start.begin() + static_cast<std::ptrdiff_t>(i) + search.starts_in[ci]);
    per_cell[ci] = merge_outcomes(of_cell);
    per_cell[ci].maximize = maximize;
    i += static_cast<std::size_t>(search.starts_in[ci]);
  }
  return true;
}

// The baseline: uniform points of the region box, as many as Ipopt evaluated, the best feasible one kept.
void sample_region(const ProofSystem& sys, const Objective& obj, const SearchSettings& st, SearchOutcome& out) {
  const std::size_t offset = static_cast<std::size_t>(own_constraint(obj.per_cell, 0));
  out.sampling_evaluations = std::max(out.ipopt_evaluations, st.min_samples);
  Rng rng(derive_seed(st.seed, 0xBA5E11E));
  std::vector<double> lo, hi;
  region_bounds(sys.region, lo, hi);
  std::vector<double> x(kRegionVariables), g(offset + obj.own_constraints());
  for (std::size_t n = 0; n < out.sampling_evaluations; ++n) {
    for (int k = 0; k < kRegionVariables; ++k) x[k] = rng.uniform(lo[k], hi[k]);
    double f = std::numeric_limits<double>::quiet_NaN();
    if (!obj.exact(x, f, g) || !std::isfinite(f)) {
      ++out.sampling_not_evaluable;
      continue;
    }
    if (obj.per_cell && !in_search_domain(sys, cell_s(g))) continue;
    if (!own_constraints_hold(obj, g, offset)) continue;
    ++out.sampling_in_domain;
    if (!out.sampling_found() || better(out.maximize, f, out.sampling_best)) {
      out.sampling_best = f;
      out.sampling_point = x;
    }
  }
}

}  // namespace

SearchOutcome worst_case_search(const ProofSystem& sys, const Objective& obj, const SearchSettings& st) {
  const bool maximize = obj.sense == Sense::Maximize;
  CellSearch search(sys, obj, st);
  std::vector<SearchOutcome> per_cell;
  if (st.ledger == nullptr) {
    std::vector<Work> all(search.cells.size());
    for (std::size_t ci = 0; ci < all.size(); ++ci) all[ci].cell = ci;
    per_cell = search.compute(all);
  } else if (!per_cell_from_ledger(search, per_cell)) {
    SearchOutcome pending;
    pending.maximize = maximize;
    pending.cells = search.cells.size();
    pending.pending = true;
    return pending;
  }
  SearchOutcome out = merge_outcomes(per_cell);
  out.maximize = maximize;
  out.cells = search.cells.size();
  sample_region(sys, obj, st, out);
  return out;
}

}  // namespace afsmc::proofs
