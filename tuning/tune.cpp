#include "tuning/tune.hpp"

#include <algorithm>

namespace afsmc::tuning {

int TuneResult::evaluations() const {
  int n = sensitivity ? sensitivity->evaluations : 0;
  for (const auto& c : controllers) n += static_cast<int>(c.search.evaluations.size()) + c.search.verifications;
  return n;
}

TuneResult tune(const study::Study& s, const Requirements& req, const TuneOptions& o) {
  TuneResult r;
  r.requirements = req;
  r.limit = actuator_limit(s);
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  for (const auto& sc : s.scenarios)
    if (sc.trajectory.kind == control::TrajectoryKind::Constant &&
        sc.disturbance.kind == control::DisturbanceKind::None)
      r.holding.push_back(
          {sc.name,
           plant.inverse_dynamics(sc.trajectory.target, Vec3<double>::Zero(), Vec3<double>::Zero()).cwiseAbs()});
  SearchOptions so = search_options(s, req);
  if (o.budget) {
    so.evaluations = *o.budget;
    so.latin_hypercube = std::min(so.latin_hypercube, *o.budget);
  }
  so.threads = o.threads;
  std::vector<control::ControllerKind> kinds{control::ControllerKind::Afsmc};
  if (o.baselines) kinds.insert(kinds.end(), {control::ControllerKind::Smc, control::ControllerKind::Ctc});
  for (const auto kind : kinds) {
    ControllerTuning c;
    c.kind = kind;
    c.search = search(s, kind, so);
    c.pareto = pareto_fronts(c.search.evaluations, r.limit);
    r.controllers.push_back(std::move(c));
  }
  if (o.sensitivity) r.sensitivity = one_at_a_time(s, req, o.threads);
  return r;
}

std::optional<study::Study> tuned_study(const study::Study& s, const ControllerTuning& c) {
  if (!c.search.best_verified) return std::nullopt;
  study::Study t = apply(s, c.search.space, c.search.best_verified->values);
  t.name = s.name + "-tuned-" + control::to_string(c.kind);
  t.description = std::string("The best ") + control::to_string(c.kind) + " tuning `afsmc tune` found for study " +
                  s.name + " (seed " + std::to_string(c.search.seed) + ", " +
                  std::to_string(c.search.evaluations.size()) +
                  " evaluations); plant.torque_limit is the actuator limit it was searched under.";
  return t;
}

}  // namespace afsmc::tuning
