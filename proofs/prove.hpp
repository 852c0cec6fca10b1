#pragma once
// All proof obligations O5-O10 for one plant, controller and region (the entry point of `afsmc prove`
// and of the study). The constants flow O5 (μ) → O9 (β1, β2) → O10.
#include <functional>
#include <string>
#include <vector>

#include "common/evidence.hpp"
#include "common/progress.hpp"
#include "control/controller_config.hpp"
#include "model/model.hpp"
#include "proofs/region.hpp"
#include "proofs/search_ledger.hpp"

namespace afsmc::proofs {

using Progress = std::function<void(const std::string&)>;

// Evidence in order: O5.symmetric, O5.positive_definite, O6, O7, O8.nominal, O8.perturbed, O9.bound,
// O10.soundness, O10.adequacy, O10.decrease, O10.gain_scale. Throws InputError for a controller without
// a sliding surface (ctc) or settings out of range. Deterministic for a given input and seed. `progress`
// hears of each obligation and cell by name, `counted` of the Ipopt starts done / total.
// `workers`: processes for the searches' cells (0: one per core); the evidence does not depend on it.
// `ledger`: a chain shared by shards in rounds (search_ledger.hpp); the evidence is meaningless while
// ledger->pending() > 0.
std::vector<Evidence> prove_all(const model::Model<double>& plant, const control::ControllerConfig& controller,
                                const Region& region, const ProofConfig& config, const Progress& progress = {},
                                const ProgressFn& counted = {}, int workers = 0, SearchLedger* ledger = nullptr);

// Throws InputError naming the field ("region.e_max", "proof.starts", ...) when out of range.
void validate_proof_input(const control::ControllerConfig& controller, const Region& region, const ProofConfig& config);

}  // namespace afsmc::proofs
