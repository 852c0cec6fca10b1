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

SearchResult search(const study::Study& s, control::ControllerKind kind, const SearchOptions& o) {
  SearchResult r;
  r.space = parameter_space(s, kind);
  r.seed = o.seed;
  const std::size_t d = r.space.dims.size();
  const int budget = std::max(1, o.evaluations);
  std::set<std::vector<double>> seen;  // a point evaluated once is not paid for again
  auto run = [&](const std::vector<std::vector<double>>& pts, const std::string& stage) {
    std::vector<std::vector<double>> take;
    for (const auto& p : pts)
      if (static_cast<int>(r.evaluations.size() + take.size()) < budget && seen.insert(p).second) take.push_back(p);
    for (auto& e : evaluate_batch(s, r.space, take, stage, o.requirements, o.screen_rk4, o.threads))
      r.evaluations.push_back(std::move(e));
  };

  std::vector<double> start(d);
  for (std::size_t j = 0; j < d; ++j) start[j] = to_unit(r.space.dims[j], r.space.dims[j].start);
  run({start}, "start");
  if (d > 0) {
    run(latin_hypercube(d, std::min(o.latin_hypercube, budget - 1),
                        derive_seed(o.seed, static_cast<std::uint64_t>(kind))),
        "latin-hypercube");
    // Restart centres: the start and hypercube points, cheapest first (ties: the earlier one).
    std::vector<int> centres(r.evaluations.size());
    for (std::size_t k = 0; k < centres.size(); ++k) centres[k] = static_cast<int>(k);
    std::stable_sort(centres.begin(), centres.end(), [&](int a, int b) {
      return r.evaluations[static_cast<std::size_t>(a)].cost < r.evaluations[static_cast<std::size_t>(b)].cost;
    });
    std::size_t next_centre = 0;
    while (static_cast<int>(r.evaluations.size()) < budget && next_centre < centres.size()) {
      std::vector<double> x = r.evaluations[static_cast<std::size_t>(centres[next_centre++])].unit;
      double fx = r.evaluations[static_cast<std::size_t>(centres[next_centre - 1])].cost;
      if (!std::isfinite(fx)) break;  // the rest are no better: nothing to descend from
      for (double step = kStep0; step >= kStepMin && static_cast<int>(r.evaluations.size()) < budget;) {
        std::vector<std::vector<double>> poll;
        for (std::size_t j = 0; j < d; ++j)
          for (const double sign : {1.0, -1.0}) {
            std::vector<double> y = x;
            y[j] = std::clamp(y[j] + sign * step, 0.0, 1.0);
            if (y[j] != x[j]) poll.push_back(std::move(y));
          }
        const std::size_t first = r.evaluations.size();
        run(poll, "pattern");
        std::optional<std::size_t> better;
        for (std::size_t k = first; k < r.evaluations.size(); ++k)
          if (r.evaluations[k].cost < (better ? r.evaluations[*better].cost : fx)) better = k;
        if (better) {
          x = r.evaluations[*better].unit;
          fx = r.evaluations[*better].cost;
        } else {
          step /= 2;
        }
      }
    }
  }

  for (const auto& e : r.evaluations) {
    if (e.outcome == Outcome::Feasible) ++r.feasible;
    else if (e.outcome == Outcome::Infeasible) ++r.infeasible;
    else ++r.unknown;
  }
  std::vector<int> order(r.evaluations.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return r.evaluations[static_cast<std::size_t>(a)].cost < r.evaluations[static_cast<std::size_t>(b)].cost;
  });
  if (!order.empty() && std::isfinite(r.evaluations[static_cast<std::size_t>(order.front())].cost))
    r.closest = order.front();
  // The screening's feasible candidates, cheapest first, until the study's own integrator confirms one.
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
  return r;
}

}  // namespace afsmc::tuning
