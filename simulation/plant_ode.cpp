#include "simulation/plant_ode.hpp"

#include <cmath>

#include "common/all_finite.hpp"

namespace afsmc::sim {

PlantOde::PlantOde(const ClosedLoopSystem& loop)
    : loop_(loop),
      plant_ad_(loop.plant.cast<AutoDiffN<kStateSize>>()),
      time_only_(loop.disturbance.target<TimeOnlyDisturbance>()) {}

Vec3<double> PlantOde::disturbance(double t, const Vec3<double>& q, const Vec3<double>& qd) const {
  if (!loop_.disturbance) return Vec3<double>::Zero();
  if (time_only_ == nullptr) return loop_.disturbance(t, q, qd);
  for (int j = 0; j < 2; ++j)
    if (cached_t_[j] == t) return cached_f_[j];
  const Vec3<double> f = (*time_only_)(t, q, qd);
  cached_t_[next_slot_] = t;
  cached_f_[next_slot_] = f;
  next_slot_ = 1 - next_slot_;
  return f;
}

int PlantOde::rhs(double t, const double* y, double* ydot) {
  const Vec3<double> q(y[0], y[1], y[2]), qd(y[3], y[4], y[5]);
  Vec3<double> tau = held_tau;
  if (loop_.integrator.mode == Mode::Continuous) tau = loop_.controller(t, q, qd, loop_.reference(t)).tau;
  const Vec3<double> f = disturbance(t, q, qd);
  if (!all_finite(tau) || !all_finite(f)) return refuse(RunStatus::NonFinite, t, "torque or disturbance not finite");
  const Mat3<double> M = loop_.plant.M(q);
  if (model::is_singular(M)) {  // so is every M with a NaN or an infinity: which one, only then
    if (!all_finite(M)) return refuse(RunStatus::MassMatrixNonFinite, t, "plant M(q) not finite");
    return refuse(RunStatus::MassMatrixSingular, t, "plant M(q) singular");
  }
  const Vec3<double> qdd = loop_.plant.acceleration(M, q, qd, tau, f);  // eq. (1)
  if (!all_finite(qdd)) return refuse(RunStatus::NonFinite, t, "plant acceleration not finite");
  for (int i = 0; i < 3; ++i) {
    ydot[i] = qd[i];
    ydot[3 + i] = qdd[i];
  }
  return 0;
}

int PlantOde::jacobian(double t, const double* y, double* jac) const {
  using AD = AutoDiffN<kStateSize>;
  Vec3<AD> q, qd;
  for (int i = 0; i < 3; ++i) {
    q[i] = AD(y[i], kStateSize, i);
    qd[i] = AD(y[3 + i], kStateSize, 3 + i);
  }
  const Vec3<double> f = disturbance(t, Vec3<double>(y[0], y[1], y[2]), Vec3<double>(y[3], y[4], y[5]));
  const Vec3<AD> qdd = plant_ad_.acceleration(plant_ad_.M(q), q, qd, held_tau.cast<AD>(), f.cast<AD>());  // eq. (1)
  for (int j = 0; j < kStateSize; ++j) {
    for (int i = 0; i < 3; ++i) {
      jac[i + kStateSize * j] = j == 3 + i ? 1.0 : 0.0;  // d q/dt = q̇
      jac[3 + i + kStateSize * j] = qdd[i].derivatives()[j];
    }
  }
  return qdd.unaryExpr([](const AD& x) { return x.value(); }).allFinite() ? 0 : 1;
}

int PlantOde::roots(double /*t*/, const double* y, double* g) const {
  g[0] = definiteness_margin(loop_.plant.M(Vec3<double>(y[0], y[1], y[2])));
  return 0;
}

// Recoverable (> 0): the integrator may be probing a trial state; it retries with a smaller step and
// fails only if the refusal persists, and then the refusal explains the failure.
int PlantOde::refuse(RunStatus s, double t, const char* what) {
  refusal_ = Refusal{s, t, what};
  return 1;
}

OdeSystem make_system(PlantOde& ode, bool sampled) {
  OdeSystem sys;
  sys.size = kStateSize;
  sys.rhs = [&ode](double t, const double* y, double* ydot) { return ode.rhs(t, y, ydot); };
  sys.num_roots = 1;
  sys.roots = [&ode](double t, const double* y, double* g) { return ode.roots(t, y, g); };
  // The analytic Jacobian assumes the torque is held; with the controller in the loop CVODE differences.
  if (sampled) sys.jacobian = [&ode](double t, const double* y, double* J) { return ode.jacobian(t, y, J); };
  return sys;
}

}  // namespace afsmc::sim
