// OA: the Lyapunov argument a registered law states for itself (control/law.hpp: argued_vdot), on the
// candidate V = ½ sᵀMs of O5. Its V̇ is computed by dual numbers of V along the motion (closed_loop.hpp), the
// same as for the paper's argument, never from the law's own formula.
#include <cmath>
#include <sstream>

#include "common/worst_tracker.hpp"
#include "proofs/objectives.hpp"
#include "proofs/obligations.hpp"
#include "proofs/sampled_identity.hpp"

namespace afsmc::proofs {

namespace {

// Stream of the sampled identity's seed (O6, O7: 6; O8: 8, 9).
constexpr std::uint64_t kOwnArgumentStream = 11;

const char* law_name(const ProofSystem& sys) { return control::to_string(sys.controller.kind); }

}  // namespace

Evidence prove_own_vdot(const ProofSystem& sys) {
  // As O8.nominal: the plant is the controller's nominal model, no disturbance (what the argument assumes).
  ProofSystem nominal = sys;
  nominal.plant = control::nominal_model(sys.controller);
  nominal.region.fext_max = Vec3<double>::Zero();
  nominal.region.parameter_deviation = 0.0;
  WorstTracker t(sys.config.identity_tolerance);
  double max_abs = 0.0;
  for_each_sample(
      nominal, kOwnArgumentStream,
      [&](const std::vector<double>& x, const ClosedLoopPoint<double>& c) {
        const double argued = control::argued_vdot(sys.controller, c.u.s, c.sw);
        max_abs = std::max(max_abs, std::abs(c.Vdot - argued));
        t.offer(std::abs(c.Vdot - argued) / (std::abs(c.Vdot) + std::abs(argued) + kIdentityTiny),
                [&] { return describe_point(x); });
      },
      [&] { t.skip(); });
  Evidence e = identity_evidence(nominal, "OA.vdot", "own argument", {},
                                 std::string("with the exact nominal model and no disturbance, dV/dt along the "
                                             "closed loop equals what the ") +
                                     law_name(sys) + " argument states (" +
                                     control::law_traits(sys.controller.kind)->argument + ")",
                                 kOwnArgumentStream);
  t.fill(e);
  e.worst_label = "max relative |dV/dt - argued dV/dt| (dV/dt by dual numbers of V along the motion)";
  e.figures["max_absolute_residual"] = max_abs;
  return e;
}

Evidence prove_own_decrease(const ProofSystem& sys, const SearchSettings& search) {
  Evidence e;
  e.strength = Strength::Searched;
  e.id = "OA.decrease";
  e.equation = "own argument";
  e.claim = "dV/dt < 0 everywhere in the region (s != 0): max dV/dt / |s|^2 < 0";
  e.region = describe_region(sys.region) + "; " + describe_domain(sys);
  e.seed = search.seed;
  // V̇ / ‖s‖²: V̇ itself tends to 0 as s → 0, a supremum Ipopt cannot converge to; the ratio stays below
  // −min K_D where the argument holds and grows without bound where a term of degree 1 in s is left over.
  const Objective o = closed_loop_objective(sys, "max dV/dt / |s|^2", Sense::Maximize, {}, {},
                                            [](const ProofSystem&, const auto& c, auto& f, auto&) {
                                              using T = std::decay_t<decltype(f)>;
                                              const T ns = norm3(c.u.s);
                                              f = T(c.Vdot / (ns * ns));
                                              return true;
                                            });
  fill_from_search(e, worst_case_search(sys, o, search), 0.0, "max dV/dt / |s|^2");
  return e;
}

}  // namespace afsmc::proofs
