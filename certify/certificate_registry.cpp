#include "certify/certificate_registry.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "certify/certificate_runs.hpp"
#include "certify/shared_run.hpp"
#include "common/errors.hpp"
#include "common/text.hpp"
#include "control/law_registry.hpp"

namespace afsmc::certify {

namespace {

constexpr CertificateFamily kStability = CertificateFamily::Stability;
constexpr CertificateFamily kTrajectory = CertificateFamily::Trajectory;

// The paper's argument (eqs. 5-10) is made for the paper's families; a registered law states its own.
bool paper_argument(const proofs::ProofSystem& sys) { return !control::is_registered(sys.controller.kind); }
bool own_argument(const proofs::ProofSystem& sys) { return control::is_registered(sys.controller.kind); }
// (9′), (10′) only where the region has a force the print's (9) leaves out.
bool corrected_argument(const proofs::ProofSystem& sys) { return paper_argument(sys) && region_has_force(sys); }

const std::vector<std::string> kConstants{"C.O5.mu", "C.O9.beta1", "C.O9.beta2"};
const std::vector<std::string> kRobustPremises{"C.O5.mu", "C.O9.beta1", "C.O9.beta2", "C.O9.force"};

}  // namespace

std::vector<std::string> registry_inconsistencies(const std::vector<Certificate>& registry) {
  std::vector<std::string> found;
  for (std::size_t i = 0; i < registry.size(); ++i) {
    const Certificate& c = registry[i];
    if (c.id.empty() || c.equation.empty() || !c.run)
      found.push_back("entry " + std::to_string(i) + ": no id, equation or run");
    for (std::size_t j = 0; j < i; ++j)
      if (registry[j].id == c.id) found.push_back(c.id + ": registered twice");
    for (const std::string& p : c.premises) {
      const auto before = std::find_if(registry.begin(), registry.begin() + static_cast<long>(i),
                                       [&](const Certificate& x) { return x.id == p; });
      if (before == registry.begin() + static_cast<long>(i))
        found.push_back(c.id + ": premise " + p + " is not registered before it");
      else if (before->family != c.family) found.push_back(c.id + ": premise " + p + " is of another family");
    }
  }
  return found;
}

namespace {

std::vector<Certificate> checked(std::vector<Certificate> registry) {
  const std::vector<std::string> found = registry_inconsistencies(registry);
  if (!found.empty()) throw std::logic_error("certificate registry: " + found.front());
  return registry;
}

}  // namespace

const std::vector<Certificate>& certificate_registry() {
  static const std::vector<Certificate> registry = checked({
      {"C.O5.lambda_min", "eq. (5)", kStability, {}, run_lambda_min},
      {"C.O5.mu", "eq. (5), (9)", kStability, {}, run_mu, paper_argument},
      {"C.O9.beta1", "eq. (9)", kStability, {}, run_beta1, paper_argument},
      {"C.O9.beta2", "eq. (9)", kStability, {}, run_beta2, paper_argument},
      {"C.O9.bound", "eq. (9)", kStability, kConstants, run_bound, paper_argument},
      {"C.O10.adequacy", "eq. (10)", kStability, kConstants, run_adequacy, paper_argument},
      {"C.O9.force", "eq. (9')", kStability, {}, run_force, corrected_argument},
      {"C.O9.bound.robust", "eq. (9')", kStability, kRobustPremises, run_bound_robust, corrected_argument},
      {"C.O10.adequacy.robust", "eq. (10')", kStability, kRobustPremises, run_adequacy_robust, corrected_argument},
      {"C.O10.decrease",
       "eq. (10)",
       kStability,
       {"C.O9.bound", "C.O10.adequacy", "C.O9.bound.robust", "C.O10.adequacy.robust"},
       run_decrease,
       paper_argument},
      {"C.OA.decrease", "own argument", kStability, {}, run_own_decrease, own_argument},
      {"R.reaching", "eqs. (3), (7)", kTrajectory, {}, run_reaching},
      {"R.invariant", "eqs. (3), (7); s = edot + lambda e", kTrajectory, {}, run_invariant},
      {"R.settling", "eqs. (3), (7); edot = s - lambda e", kTrajectory, {"R.invariant"}, run_settling},
      {"R.sampled", "eqs. (1), (3), (7); zero-order hold", kTrajectory, {"R.invariant", "R.settling"}, run_sampled},
  });
  return registry;
}

const Certificate* find_certificate(std::string_view id) {
  for (const Certificate& c : certificate_registry())
    if (c.id == id) return &c;
  return nullptr;
}

std::vector<std::string> certificate_ids(CertificateFamily family) {
  std::vector<std::string> ids;
  for (const Certificate& c : certificate_registry())
    if (c.family == family) ids.push_back(c.id);
  return ids;
}

std::vector<std::string> all_certificate_ids() {
  std::vector<std::string> ids;
  for (const Certificate& c : certificate_registry()) ids.push_back(c.id);
  return ids;
}

void validate_certificate_ids(const std::vector<std::string>& ids, const std::string& path) {
  std::string allowed;
  for (const Certificate& c : certificate_registry()) allowed.append(allowed.empty() ? "" : ", ").append(c.id);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string field = path + "[" + std::to_string(i) + "]";
    if (!find_certificate(ids[i]))
      throw InputError(field, "unknown certificate id " + quote_input(ids[i]) + " (allowed: " + allowed + ")");
    if (std::find(ids.begin(), ids.begin() + static_cast<long>(i), ids[i]) != ids.begin() + static_cast<long>(i))
      throw InputError(field, "duplicate certificate id " + quote_input(ids[i]));
  }
}

std::vector<Evidence> run_certificates(CertifyContext& context, CertificateFamily family,
                                       const std::vector<std::string>& only) {
  const std::vector<Certificate>& registry = certificate_registry();
  for (const std::string& id : only) {
    const Certificate* c = find_certificate(id);
    if (!c || c->family != family) throw InputError("certificate id", "unknown \"" + id + "\"");
  }
  // Those asked for and, walking back (premises come first), everything they rest on.
  std::set<std::string> needed(only.begin(), only.end());
  for (auto it = registry.rbegin(); it != registry.rend(); ++it)
    if (it->family == family && (only.empty() || needed.count(it->id)))
      needed.insert(it->premises.begin(), it->premises.end());
  std::set<std::string> pending;
  std::vector<Evidence> out;
  for (const Certificate& c : registry) {
    if (c.family != family || !(only.empty() || needed.count(c.id)) || (c.applies && !c.applies(context.sys))) continue;
    if (std::any_of(c.premises.begin(), c.premises.end(), [&](const std::string& p) { return pending.count(p) > 0; }))
      break;  // it rests on a run another shard has not finished
    const std::size_t mark = pending_runs(context.budget);
    std::vector<Evidence> evidence = c.run(c, context);
    if (pending_runs(context.budget) > mark) pending.insert(c.id);
    if (only.empty() || std::find(only.begin(), only.end(), c.id) != only.end())
      for (Evidence& e : evidence) out.push_back(std::move(e));
  }
  return out;
}

}  // namespace afsmc::certify
