#include "tuning/search.hpp"

#include <algorithm>
#include <future>
#include <set>
#include <thread>

#include "common/rng.hpp"

namespace afsmc::tuning {
namespace {

constexpr double kStep0 = 0.125, kStepMin = 1.0 / 256;

int thread_count(int threads, std::size_t jobs) {
  const int hw = std::max(1u, std::thread::hardware_concurrency());
  const int n = threads > 0 ? threads : hw;
  return std::max(1, std::min<int>(n, static_cast<int>(jobs)));
}

// n points stratified in every coordinate: coordinate j of point k is in stratum perm_j[k] of n.
std::vector<std::vector<double>> latin_hypercube(std::size_t dims, int n, std::uint64_t seed) {
  std::vector<std::vector<double>> pts(static_cast<std::size_t>(n), std::vector<double>(dims));
  for (std::size_t j = 0; j < dims; ++j) {
    Rng rng(derive_seed(seed, j));
    std::vector<int> perm(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) perm[static_cast<std::size_t>(k)] = k;
    for (int k = n - 1; k > 0; --k) {  // Fisher-Yates with the project's RNG (std::shuffle is not portable)
      const int r = static_cast<int>(rng.next() % static_cast<std::uint64_t>(k + 1));
      std::swap(perm[static_cast<std::size_t>(k)], perm[static_cast<std::size_t>(r)]);
    }
    for (int k = 0; k < n; ++k)
      pts[static_cast<std::size_t>(k)][j] = (perm[static_cast<std::size_t>(k)] + rng.uniform()) / n;
  }
  return pts;
}

}  // namespace

SearchOptions search_options(const study::Study& s, const Requirements& req) {
  SearchOptions o;
  o.requirements = req;
  o.evaluations = s.tuning.evaluations;
  o.latin_hypercube = s.tuning.latin_hypercube;
  o.seed = s.tuning.seed;
  return o;
}

std::vector<Evaluation> evaluate_batch(const study::Study& base, const ParameterSpace& space,
                                       const std::vector<std::vector<double>>& points, const std::string& stage,
                                       const Requirements& req, bool screen_rk4, int threads) {
  std::vector<Evaluation> out(points.size());
  auto one = [&](std::size_t k) {
    std::vector<double> values(space.dims.size());
    for (std::size_t j = 0; j < values.size(); ++j) values[j] = to_value(space.dims[j], points[k][j]);
    Evaluation e = evaluate(apply(base, space, values), req, screen_rk4);
    e.unit = points[k];
    e.values = std::move(values);
    e.stage = stage;
    out[k] = std::move(e);
  };
  const int n = thread_count(threads, points.size());
  if (n <= 1) {
    for (std::size_t k = 0; k < points.size(); ++k) one(k);
    return out;
  }
  // Worker w takes points w, w + n, ...: each result lands in its own slot.
  std::vector<std::future<void>> workers;
  for (int w = 0; w < n; ++w)
    workers.push_back(std::async(std::launch::async, [&, w] {
      for (std::size_t k = static_cast<std::size_t>(w); k < points.size(); k += static_cast<std::size_t>(n)) one(k);
    }));
  for (auto& f : workers) f.get();  // rethrows the first exception
  return out;
}

namespace {

// The screening runs within the budget: a point evaluated once is not paid for again.
struct Screening {
  const study::Study& s;
  const SearchOptions& o;
  SearchResult& r;
  int budget = 1;
  std::set<std::vector<double>> seen;

  bool left() const { return static_cast<int>(r.evaluations.size()) < budget; }
  void run(const std::vector<std::vector<double>>& pts, const std::string& stage) {
    std::vector<std::vector<double>> take;
    for (const auto& p : pts)
      if (static_cast<int>(r.evaluations.size() + take.size()) < budget && seen.insert(p).second) take.push_back(p);
    for (auto& e : evaluate_batch(s, r.space, take, stage, o.requirements, o.screen_rk4, o.threads))
      r.evaluations.push_back(std::move(e));
  }
};

// The evaluations' indices, cheapest first (ties: the earlier one).
std::vector<int> cheapest_first(const std::vector<Evaluation>& ev) {
  std::vector<int> order(ev.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return ev[static_cast<std::size_t>(a)].cost < ev[static_cast<std::size_t>(b)].cost;
  });
  return order;
}

// A compass search from x (cost fx): poll ±step along every coordinate, move to the cheapest better point,
// halve the step when none is better, until the step is below kStepMin or the budget is spent.
void pattern_search(Screening& sc, std::vector<double> x, double fx) {
  const std::vector<Evaluation>& ev = sc.r.evaluations;
  for (double step = kStep0; step >= kStepMin && sc.left();) {
    std::vector<std::vector<double>> poll;
    for (std::size_t j = 0; j < x.size(); ++j)
      for (const double sign : {1.0, -1.0}) {
        std::vector<double> y = x;
        y[j] = std::clamp(y[j] + sign * step, 0.0, 1.0);
        if (y[j] != x[j]) poll.push_back(std::move(y));
      }
    const std::size_t first = ev.size();
    sc.run(poll, "pattern");
    std::optional<std::size_t> better;
    for (std::size_t k = first; k < ev.size(); ++k)
      if (ev[k].cost < (better ? ev[*better].cost : fx)) better = k;
    if (better) {
      x = ev[*better].unit;
      fx = ev[*better].cost;
    } else {
      step /= 2;
    }
  }
}

// Restart centres: the start and hypercube points evaluated so far, cheapest first, while the budget lasts.
void restarts(Screening& sc) {
  const std::vector<int> centres = cheapest_first(sc.r.evaluations);
  for (std::size_t next = 0; sc.left() && next < centres.size(); ++next) {
    const Evaluation& centre = sc.r.evaluations[static_cast<std::size_t>(centres[next])];
    if (!std::isfinite(centre.cost)) break;  // the rest are no better: nothing to descend from
    pattern_search(sc, centre.unit, centre.cost);
  }
}

// The screening's feasible candidates, cheapest first, until the study's own integrator confirms one.
void verify_cheapest(const study::Study& s, const SearchOptions& o, const std::vector<int>& order, SearchResult& r) {
  for (const int k : order) {
    const Evaluation& cand = r.evaluations[static_cast<std::size_t>(k)];
    if (cand.outcome != Outcome::Feasible || r.verifications >= o.verify) break;
    ++r.verifications;
    Evaluation v = evaluate(apply(s, r.space, cand.values), o.requirements, false);
    v.unit = cand.unit;
    v.values = cand.values;
    v.stage = "verify";
    if (v.outcome == Outcome::Feasible) {
      r.best = k;
      r.best_verified = std::move(v);
      break;
    }
    ++r.verification_failures;
  }
}

}  // namespace

// The study's start, a Latin hypercube, compass searches from the cheapest points, then the cheapest
// feasible screening result confirmed by the study's own integrator.
SearchResult search(const study::Study& s, control::ControllerKind kind, const SearchOptions& o) {
  SearchResult r;
  r.space = parameter_space(s, kind);
  r.seed = o.seed;
  const std::size_t d = r.space.dims.size();
  Screening sc{s, o, r, std::max(1, o.evaluations), {}};
  std::vector<double> start(d);
  for (std::size_t j = 0; j < d; ++j) start[j] = to_unit(r.space.dims[j], r.space.dims[j].start);
  sc.run({start}, "start");
  if (d > 0) {
    sc.run(latin_hypercube(d, std::min(o.latin_hypercube, sc.budget - 1),
                           derive_seed(o.seed, static_cast<std::uint64_t>(kind))),
           "latin-hypercube");
    restarts(sc);
  }
  for (const auto& e : r.evaluations) {
    if (e.outcome == Outcome::Feasible) ++r.feasible;
    else if (e.outcome == Outcome::Infeasible) ++r.infeasible;
    else ++r.unknown;
  }
  const std::vector<int> order = cheapest_first(r.evaluations);
  if (!order.empty() && std::isfinite(r.evaluations[static_cast<std::size_t>(order.front())].cost))
    r.closest = order.front();
  verify_cheapest(s, o, order, r);
  return r;
}

}  // namespace afsmc::tuning
