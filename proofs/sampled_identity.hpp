#pragma once
// Sampling of the identities (O6-O8, OA.vdot): identities hold everywhere or fail at generic points, so they
// are sampled uniformly over the region box, every |s_i| >= δ (proof.orthant_margin).
#include <string>
#include <vector>

#include "common/evidence.hpp"
#include "common/rng.hpp"
#include "proofs/closed_loop.hpp"
#include "proofs/search.hpp"

namespace afsmc::proofs {

inline constexpr double kIdentityTiny = 1e-300;

// Calls fn(closed loop) at `samples` uniform points of the region with every |s_i| ≥ δ; `skip()` for the
// points where the plant refuses M(q).
template <class Fn, class Skip>
void for_each_sample(const ProofSystem& sys, std::uint64_t stream, Fn fn, Skip skip) {
  std::vector<double> lo, hi;
  region_bounds(sys.region, lo, hi);
  Rng rng(derive_seed(sys.config.seed, stream));
  std::vector<double> x(kRegionVariables);
  std::size_t done = 0;
  for (std::size_t tries = 0; done < static_cast<std::size_t>(sys.config.samples) &&
                              tries < 100 * static_cast<std::size_t>(sys.config.samples);
       ++tries) {
    for (int k = 0; k < kRegionVariables; ++k) x[k] = rng.uniform(lo[k], hi[k]);
    const RegionPoint<double> p = unpack_point(x);
    const Vec3<double> s = sliding_variable(sys, p);
    if (s.cwiseAbs().minCoeff() < sys.config.orthant_margin) continue;
    ++done;
    const ClosedLoopPoint<double> c = closed_loop(sys, p);
    if (!c.ok) {
      skip();
      continue;
    }
    fn(x, c);
  }
}

inline Evidence identity_evidence(const ProofSystem& sys, std::string id, std::string equation, PaperItems paper_items,
                                  std::string claim, std::uint64_t stream) {
  Evidence e;
  e.strength = Strength::Identity;
  e.id = std::move(id);
  e.equation = std::move(equation);
  e.paper_items = std::move(paper_items);
  e.claim = std::move(claim);
  e.region = describe_region(sys.region) +
             "; sampled uniformly, every |s_i| >= " + std::to_string(sys.config.orthant_margin) + "; plant " +
             model::to_string(sys.plant.variant()) + ", nominal " + model::to_string(sys.controller.nominal_variant) +
             (control::is_registered(sys.controller.kind)
                  ? std::string(", controller ") + control::to_string(sys.controller.kind)
                  : ", law " + std::string(control::to_string(sys.controller.law)));
  e.seed = derive_seed(sys.config.seed, stream);
  return e;
}

}  // namespace afsmc::proofs
