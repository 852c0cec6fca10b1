#include "proofs/prove.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "proofs/obligations.hpp"

namespace afsmc::proofs {

namespace {

void require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw InputError(field, reason);
}

}  // namespace

void validate_proof_input(const control::ControllerConfig& controller, const Region& r, const ProofConfig& c) {
  require(controller.kind != control::ControllerKind::Ctc, "controller.kind",
          "the proof obligations concern the sliding mode controllers (afsmc, smc), not ctc");
  for (int i = 0; i < 3; ++i) {
    std::string j = "[";  // built piecewise: GCC 12 warns falsely (-Wrestrict) on "[" + to_string + "]"
    j += std::to_string(i);
    j += ']';
    require(std::isfinite(r.q_lo[i]) && std::isfinite(r.q_hi[i]) && r.q_lo[i] <= r.q_hi[i], "region.q_lo" + j,
            "must be finite and <= region.q_hi");
    require(std::isfinite(r.qd_max[i]) && r.qd_max[i] >= 0, "region.qd_max" + j, "must be finite and >= 0");
    require(std::isfinite(r.e_max[i]) && r.e_max[i] >= 0, "region.e_max" + j, "must be finite and >= 0");
    require(std::isfinite(r.ed_max[i]) && r.ed_max[i] >= 0, "region.ed_max" + j, "must be finite and >= 0");
    require(std::isfinite(r.qdd_des_max[i]) && r.qdd_des_max[i] >= 0, "region.qdd_des_max" + j, "must be finite and >= 0");
    require(std::isfinite(r.fext_max[i]) && r.fext_max[i] >= 0, "region.fext_max" + j, "must be finite and >= 0");
    require(std::isfinite(controller.switching.phi[i]) && controller.switching.phi[i] > 0, "controller.switching.phi" + j,
            "must be > 0");
    require(std::isfinite(controller.switching.K[i]) && controller.switching.K[i] >= 0, "controller.switching.K" + j,
            "must be finite and >= 0");
  }
  require(std::isfinite(r.parameter_deviation) && r.parameter_deviation >= 0 && r.parameter_deviation < 1,
          "region.parameter_deviation", "must be in [0, 1)");
  require(c.starts >= 1, "proof.starts", "must be >= 1");
  require(c.samples >= 1, "proof.samples", "must be >= 1");
  require(c.max_iterations >= 1, "proof.max_iterations", "must be >= 1");
  require(std::isfinite(c.tolerance) && c.tolerance > 0, "proof.tolerance", "must be > 0");
  require(std::isfinite(c.orthant_margin) && c.orthant_margin > 0, "proof.orthant_margin", "must be > 0");
  require(std::isfinite(c.identity_tolerance) && c.identity_tolerance > 0, "proof.identity_tolerance", "must be > 0");
}

std::vector<Evidence> prove_all(const model::Model<double>& plant, const control::ControllerConfig& controller,
                                const Region& region, const ProofConfig& config, const Progress& progress) {
  validate_proof_input(controller, region, config);
  const ProofSystem sys{plant, controller, region, config};
  SearchSettings search;
  search.starts = config.starts;
  search.seed = config.seed;
  search.solver.max_iterations = config.max_iterations;
  search.solver.tolerance = config.tolerance;
  search.progress = progress;
  auto step = [&](const std::string& what) {
    if (progress) progress(what);
  };

  std::vector<Evidence> all;
  auto append = [&all](std::vector<Evidence> v) {
    for (auto& e : v) all.push_back(std::move(e));
  };
  step("O5: Lyapunov candidate");
  O5Result o5 = prove_o5(sys, search);
  append(o5.evidence);
  step("O6, O7: eqs. (6), (7)");
  append(prove_o6_o7(sys));
  step("O8: eq. (8)");
  append(prove_o8(sys));
  step("O9: bound (9)");
  O9Result o9 = prove_o9(sys, search, o5.mu, o5.mu_reliable);
  append(o9.evidence);
  step("O10: gain condition (10)");
  append(prove_o10(sys, search, o9.constants, o9.reliable));
  return all;
}

}  // namespace afsmc::proofs
