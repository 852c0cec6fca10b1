#pragma once
// The manipulator model behind one interface, for either variant and any scalar.
// Contract: M, h, G, F and energies are defined everywhere; C only where the variant defines a
// Christoffel matrix (the printed eq. 2 gives velocity terms, not C); forward dynamics refuses a
// mass matrix that is not finite, singular or indefinite instead of returning numbers.
#include <Eigen/LU>
#include <optional>
#include <string>

#include "common/dual.hpp"
#include "common/enum_names.hpp"
#include "model/lagrangian_model.hpp"
#include "model/printed_model.hpp"

namespace afsmc::model {

enum class Variant { Printed, Lagrangian };
inline constexpr EnumNames<Variant, 2> kVariantNames{
    {{Variant::Printed, "printed"}, {Variant::Lagrangian, "lagrangian"}}};
const char* to_string(Variant v);
// Throws InputError(field, ...) for an unknown name.
Variant parse_variant(const std::string& name, const std::string& field);

enum class MassStatus { Ok, NonFinite, Singular, Indefinite };
const char* to_string(MassStatus s);

// How usable M(q) is for forward dynamics, judged on its double values.
struct MassCheck {
  MassStatus status = MassStatus::Ok;
  double min_eig_sym = 0.0;  // least eigenvalue of (M + Mᵀ)/2
  double det = 0.0;
};
MassCheck check_mass_matrix(const Mat3<double>& M);
// check_mass_matrix's status alone, without the eigenvalue and determinant that only a refusal's message
// needs: what the simulator asks at every sample.
MassStatus mass_status(const Mat3<double>& M);

// |det M| / Π_j ‖column j‖, in [0, 1] by Hadamard's inequality: 1 for a diagonal M, 0 for a singular one,
// and unchanged when a joint's units (a column) are rescaled. M counts as singular at or below
// kSingularRatio. A threshold on det M against the largest entry cubed would instead call the diagonal
// M of the consistent model singular once q3 is large (M11 ∝ q3², condition number ≈ 1e6 at q3 ≈ 1100 m).
double singularity_ratio(const Mat3<double>& M);
inline constexpr double kSingularRatio = 1e-12;
// The singularity test of check_mass_matrix alone (no eigenvalues): what the simulator's right-hand side
// refuses at every evaluation. singularity_ratio(M) <= kSingularRatio, decided without its root and division
// where it can be (the two differ only in the last bits of a ratio at the threshold).
bool is_singular(const Mat3<double>& M);

template <class T>
struct Acceleration {
  Vec3<T> qdd;
  MassCheck mass;
  bool ok() const { return mass.status == MassStatus::Ok; }
};

template <class T>
class Model {
 public:
  Model(Variant variant, Parameters<T> params) : variant_(variant), p_(std::move(params)) {}

  Variant variant() const { return variant_; }
  const Parameters<T>& parameters() const { return p_; }
  template <class U>
  Model<U> cast() const {
    return Model<U>(variant_, p_.template cast<U>());
  }

  // eq. (1) M(q); eq. (2) A for the printed variant.
  Mat3<T> M(const Vec3<T>& q) const {
    return variant_ == Variant::Printed ? printed::mass_matrix(p_, q) : lagrangian::mass_matrix(p_, q);
  }
  // eq. (1) C(q, q̇)q̇; eq. (2) B[θ̇1², q̇2², q̇3²] + C[θ̇1q̇2, θ̇1q̇3, q̇2q̇3] for the printed variant.
  Vec3<T> h(const Vec3<T>& q, const Vec3<T>& qd) const {
    return variant_ == Variant::Printed ? printed::velocity_terms(p_, q, qd) : lagrangian::velocity_terms(p_, q, qd);
  }
  // The Christoffel C(q, q̇), where the variant defines one.
  std::optional<Mat3<T>> C(const Vec3<T>& q, const Vec3<T>& qd) const {
    if (variant_ == Variant::Printed) return std::nullopt;
    return lagrangian::coriolis_matrix(p_, q, qd);
  }
  // eq. (1) G(q); eq. (2) D.
  Vec3<T> G(const Vec3<T>& q) const {
    return variant_ == Variant::Printed ? printed::gravity(p_, q) : lagrangian::gravity(p_, q);
  }
  // Friction F(q̇) (viscous + smoothed Coulomb). eq. (1) prints "F(q)q"; eq. (2) has none; the issue's
  // reading F(q̇) is the physical one. Zero with the default parameters, so the difference is moot there.
  Vec3<T> F(const Vec3<T>& qd) const {
    using std::tanh;
    Vec3<T> f;
    for (int i = 0; i < 3; ++i) f[i] = T(p_.viscous[i] * qd[i] + p_.coulomb[i] * tanh(T(qd[i] / p_.coulomb_smoothing)));
    return f;
  }
  T kinetic_energy(const Vec3<T>& q, const Vec3<T>& qd) const { return T(0.5 * qd.dot(M(q) * qd)); }
  T potential_energy(const Vec3<T>& q) const {
    return variant_ == Variant::Printed ? printed::potential_energy(p_, q) : lagrangian::potential_energy(p_, q);
  }

  // Ṁ = d/dt M(q(t)) along q̇, from the one implementation of M via dual numbers.
  Mat3<T> Mdot(const Vec3<T>& q, const Vec3<T>& qd) const {
    const Model<Dual<T>> dual = cast<Dual<T>>();
    return dual_part(dual.M(make_dual(q, qd)));
  }
  // ∂M/∂q_k.
  Mat3<T> dM_dq(const Vec3<T>& q, int k) const {
    Vec3<T> dir = Vec3<T>::Constant(T(0.0));
    dir[k] = T(1.0);
    return Mdot(q, dir);
  }

  // τ = M q̈ + h + F + G + f_ext  (eq. 1 with f_ext moved right-to-left).
  Vec3<T> inverse_dynamics(const Vec3<T>& q, const Vec3<T>& qd, const Vec3<T>& qdd,
                           const Vec3<T>& f_ext = Vec3<T>::Constant(T(0.0))) const {
    return M(q) * qdd + h(q, qd) + F(qd) + G(q) + f_ext;
  }

  // τ − f_ext − h − F − G: what eq. (1) leaves for M q̈.
  Vec3<T> unbalanced_force(const Vec3<T>& q, const Vec3<T>& qd, const Vec3<T>& tau, const Vec3<T>& f_ext) const {
    return tau - f_ext - h(q, qd) - F(qd) - G(q);
  }
  // q̈ = M⁻¹(τ − f_ext − h − F − G) for m = M(q), unchecked: callers decide first whether m is usable
  // (forward_dynamics by check_mass_matrix, the simulator by is_singular at every evaluation).
  Vec3<T> acceleration(const Mat3<T>& m, const Vec3<T>& q, const Vec3<T>& qd, const Vec3<T>& tau,
                       const Vec3<T>& f_ext) const {
    return eigen_mat_vec(Mat3<T>(m.inverse()), unbalanced_force(q, qd, tau, f_ext));  // m.inverse() * u, its bits
  }

  // q̈ = M⁻¹(τ − f_ext − h − F − G), or a refusal with the reason in `mass`.
  Acceleration<T> forward_dynamics(const Vec3<T>& q, const Vec3<T>& qd, const Vec3<T>& tau,
                                   const Vec3<T>& f_ext = Vec3<T>::Constant(T(0.0))) const {
    const Mat3<T> m = M(q);
    Acceleration<T> a;
    a.mass = check_mass_matrix(value_of(m));
    if (!a.ok()) {
      a.qdd = Vec3<T>::Constant(T(std::numeric_limits<double>::quiet_NaN()));
      return a;
    }
    a.qdd = acceleration(m, q, qd, tau, f_ext);  // eq. (1)
    return a;
  }

 private:
  Variant variant_;
  Parameters<T> p_;
};

}  // namespace afsmc::model
