#pragma once
// The parts of one step of enclose_run, exposed so that tests can check them against each other: the image of
// a point under the undisturbed sample map x_k → Φ(x_k, u(x_k)), and the interval Jacobian J of that map over
// a box, which the mean-value form multiplies the set's radius by. By the mean-value theorem, for any two
// points y, z of the box Φ(y) − Φ(z) ∈ J·(y − z): a J that misses a term is caught there, which the point runs'
// containment cannot do (their radius, about 10⁻¹², hides J).
#include <optional>

#include "control/controller.hpp"
#include "enclose/lohner.hpp"
#include "enclose/sampled_enclosure.hpp"

namespace afsmc::enclose {

// Where the step is taken: the sample's time and the box centre ± radius over (q, q̇, δ), δ the parameters'
// deviations (m1, m2, m3, Iz as m_k (1 + δ_k)); the radius of δ is options.parameter_deviation's. With `basis`
// (an orthogonal 6×6 A) the set is centre + A r, r ∈ [−radius, radius]⁶, as Lohner's sets are.
struct SampleMapBox {
  double t = 0.0;
  Vec6<double> centre = Vec6<double>::Zero();
  double radius = 0.0;  // of each state component (of each r_m with a basis)
  std::optional<Eigen::Matrix<double, 6, 6>> basis;
};

struct SampleMapJacobian {
  IMatX jacobian;              // ∂x_{k+1}/∂(x_k, δ): 6 rows, 6 + (4 with a parameter box) columns
  Vec3<Interval> torque_over;  // τ over the box: what the held-torque form holds
  // The step's factored form on a set wider than the point runs' (order 3, through the controller): with
  // x = x̂ + A r, Φ(x) − Φ(x̂) ∈ ja r + inputs [−1, 1]³ + input_box, so for y, z of the set
  // Φ(y) − Φ(z) ∈ ja (r_y − r_z) + 2 (inputs [−1, 1]³ + input_box).
  struct Factored {
    IMatX ja;                // J_x A + J_τ mid(∂τ/∂x A) (rows and columns of (x, δ))
    Eigen::MatrixXd inputs;  // the law's spread over the set along J_τ's columns (n × 3)
    IVecX input_box;
  };
  std::optional<Factored> factored;
};

// J at the series order `order` (2, or 3; 3 with a parameter box), through the controller's derivative or with
// the torque held at its enclosure over the box. cut_order > 0 is a negative control: J's series through
// h^cut_order without its remainder (unsound). Throws std::invalid_argument for an order out of range or a
// bounded disturbance (the map is then set-valued), std::runtime_error where the step itself would stop.
SampleMapJacobian sample_map_jacobian(const LoopSpec& loop, const EnclosureOptions& options, const SampleMapBox& box,
                                      int order, bool through_controller, int cut_order = 0);

// A set centre + A r + G g of the state (no parameter box) at t: r ∈ [−r_radius, r_radius], g ∈ [−1, 1]^m.
struct SampleMapSet {
  double t = 0.0;
  Vec6<double> centre = Vec6<double>::Zero();
  Eigen::Matrix<double, 6, 6> basis = Eigen::Matrix<double, 6, 6>::Identity();
  Vec6<double> r_radius = Vec6<double>::Zero();
  Eigen::MatrixXd generators = Eigen::MatrixXd::Zero(6, 0);
};

// The controller's enclosure over that set as the step takes it (control_over: the centred forms and, under a
// bounded disturbance, the joints' outputs over pieces of the set's box): its s and τ must hold the law at every
// point of the set. Allowed under a bounded disturbance (the controller does not see it); throws
// std::invalid_argument with a parameter box, std::runtime_error where the step itself would stop.
control::ControlOutput<Interval> controller_over_set(const LoopSpec& loop, const EnclosureOptions& options,
                                                     const SampleMapSet& set);

// The enclosure of Φ(x, u(x)) for the point x at t, the plant's deviated parameters m_k (1 + delta_k); with
// `held_torque`, Φ(x, τ) for that τ instead of the controller's.
IVec6 sample_map_image(const LoopSpec& loop, const EnclosureOptions& options, double t, const Vec6<double>& x,
                       const std::array<double, model::kDeviatedParameters>& delta,
                       const std::optional<Vec3<Interval>>& held_torque = std::nullopt);

// The a-priori box of the flow from the point x over the sample at t (through the controller): the box the
// Picard iteration proved to hold the solution on [t, t + Ts], over which the Lagrange remainder is taken.
IVec6 sample_map_apriori(const LoopSpec& loop, const EnclosureOptions& options, double t, const Vec6<double>& x);

}  // namespace afsmc::enclose
