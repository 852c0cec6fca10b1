#include "proofs/prove.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "common/field_checks.hpp"
#include "control/validate.hpp"
#include "proofs/obligations.hpp"

namespace afsmc::proofs {

namespace {

using checks::require;

}  // namespace

void validate_proof_input(const control::ControllerConfig& controller, const Region& r, const ProofConfig& c) {
  require(controller.kind != control::ControllerKind::Ctc, "controller.kind",
          "the proof obligations concern the controllers with a sliding surface (afsmc, smc, registered laws), not "
          "ctc");
  control::validate(controller, "controller");
  // The cells of the searches split each |s_i| at φ_i, whatever the switching kind.
  checks::positive(controller.switching.phi, "controller.switching.phi");
  validate(r, "region");
  validate(c, "proof");
}

const std::vector<Obligation>& obligation_registry() {
  static const std::vector<Obligation> registry{
      {"O5: Lyapunov candidate", "eq. (5)",
       [](ProofContext& c) {
         O5Result o5 = prove_o5(c.sys, c.search);
         c.mu = o5.mu;
         c.mu_reliable = o5.mu_reliable;
         return o5.evidence;
       }},
      {"O6, O7: eqs. (6), (7)", "eqs. (6), (7)", [](ProofContext& c) { return prove_o6_o7(c.sys); }},
      {"O8: eq. (8)", "eq. (8)", [](ProofContext& c) { return prove_o8(c.sys); }, control::is_eq3_law},
      {"O9: bound (9)", "eq. (9)",
       [](ProofContext& c) {
         O9Result o9 = prove_o9(c.sys, c.search, c.mu, c.mu_reliable);
         c.constants = o9.constants;
         c.constants_reliable = o9.reliable;
         return o9.evidence;
       },
       control::is_eq3_law},
      {"O10: gain condition (10)", "eq. (10)",
       [](ProofContext& c) { return prove_o10(c.sys, c.search, c.constants, c.constants_reliable); },
       control::is_eq3_law},
      {"OA: the law's own argument", "own argument",
       [](ProofContext& c) {
         return std::vector<Evidence>{prove_own_vdot(c.sys), prove_own_decrease(c.sys, c.search)};
       },
       control::is_registered},
  };
  return registry;
}

std::vector<Evidence> prove_all(const model::Model<double>& plant, const control::ControllerConfig& controller,
                                const Region& region, const ProofConfig& config, const Progress& progress,
                                const ProgressFn& counted, int workers, SearchLedger* ledger) {
  validate_proof_input(controller, region, config);
  const ProofSystem sys{plant, controller, region, config};
  SearchSettings search = search_settings(config);
  search.progress = progress;
  search.counted = counted;
  search.workers = workers;
  search.ledger = ledger;

  ProofContext context{sys, search, 0.0, false, Constants{}, false};
  std::vector<Evidence> all;
  for (const Obligation& o : obligation_registry()) {
    if (o.applies && !o.applies(controller.kind)) continue;
    if (progress) progress(o.step);
    for (Evidence& e : o.run(context)) all.push_back(std::move(e));
  }
  return all;
}

}  // namespace afsmc::proofs
