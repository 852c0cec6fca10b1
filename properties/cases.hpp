#pragma once
// The inputs the properties are evaluated on (one struct per kind of case), and how rapidcheck shows
// them in a counterexample: every double with 17 significant digits, so that a printed counterexample
// can be pinned as a regression test exactly.
#include <array>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "common/scalar.hpp"
#include "control/controller_config.hpp"
#include "control/signal_config.hpp"
#include "proofs/region_point.hpp"

namespace afsmc::properties {

using Counterexample = std::map<std::string, std::vector<double>>;

struct JointState {
  Vec3<double> q = Vec3<double>::Zero();
  Vec3<double> qd = Vec3<double>::Zero();
};

// e = q_d − q, ė = q̇_d − q̇.
struct TrackingError {
  Vec3<double> e = Vec3<double>::Zero();
  Vec3<double> ed = Vec3<double>::Zero();
};

// Relative deviations δ of the plant's m1, m2, m3, Iz: the plant has p·(1 + δ).
struct Deviation {
  std::array<double, proofs::kDeviations> delta{};
};

// A state of the model properties with the q̈ (round trip) and τ (energy balance) used there.
struct ModelCase {
  JointState x;
  Vec3<double> qdd = Vec3<double>::Zero();
  Vec3<double> tau = Vec3<double>::Zero();
  Deviation dev;
};

// One joint's tuner inputs (e, ė), a second point (e + de, ė + ded) and an ë for λ̇.
struct FuzzyCase {
  int joint = 0;
  double e = 0.0, ed = 0.0;
  double de = 0.0, ded = 0.0;
  double edd = 0.0;
};

// A point of the proof region: q, q̇, e, ė, q̈_d, f_ext and the plant deviations (q_d = q + e, q̇_d = q̇ + ė).
struct LawCase {
  proofs::RegionPoint<double> x;
};

// A closed-loop run: initial tracking error against the reference at t = 0, the reference, the
// disturbance acting on the plant, the plant's parameter deviations.
struct LoopCase {
  TrackingError e0;
  control::TrajectoryConfig trajectory;
  control::DisturbanceConfig disturbance;
  Deviation dev;
};

// A closed-loop run on a short random horizon, for the integrator comparison.
struct NumericsCase {
  LoopCase loop;
  double horizon = 0.1;
};

// The named parts of a case, for Evidence::counterexample.
Counterexample describe(const ModelCase& c);
Counterexample describe(const FuzzyCase& c);
Counterexample describe(const LawCase& c);
Counterexample describe(const LoopCase& c);
Counterexample describe(const NumericsCase& c);

// rapidcheck's hook for showing a value (found by argument-dependent lookup).
void showValue(const JointState& v, std::ostream& os);
void showValue(const TrackingError& v, std::ostream& os);
void showValue(const Deviation& v, std::ostream& os);
void showValue(const ModelCase& v, std::ostream& os);
void showValue(const FuzzyCase& v, std::ostream& os);
void showValue(const LawCase& v, std::ostream& os);
void showValue(const LoopCase& v, std::ostream& os);
void showValue(const NumericsCase& v, std::ostream& os);

// "[a, b, c]" with 17 significant digits.
std::string show_vec(const Vec3<double>& v);

}  // namespace afsmc::properties

// The configuration structs appear in counterexamples of the suite's own properties; rapidcheck looks
// for showValue in the namespace of the type.
namespace afsmc::control {
void showValue(const TrajectoryConfig& v, std::ostream& os);
void showValue(const DisturbanceConfig& v, std::ostream& os);
void showValue(const FuzzyConfig& v, std::ostream& os);
void showValue(const SwitchingConfig& v, std::ostream& os);
void showValue(const ControllerConfig& v, std::ostream& os);
}  // namespace afsmc::control
