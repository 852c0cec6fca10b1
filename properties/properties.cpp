#include "properties/properties.hpp"

#include <algorithm>

#include "common/errors.hpp"
#include "properties/fuzzy_properties.hpp"
#include "properties/law_properties.hpp"
#include "properties/loop_properties.hpp"
#include "properties/model_properties.hpp"
#include "properties/numerics_properties.hpp"

namespace afsmc::properties {

std::vector<Property> make_suite(const SuiteConfig& c) {
  std::vector<Property> all;
  for (auto&& layer :
       {model_properties(c), fuzzy_properties(c), law_properties(c), loop_properties(c), numerics_properties(c)}) {
    all.insert(all.end(), layer.begin(), layer.end());
  }
  return all;
}

std::vector<std::string> property_ids(const std::vector<Property>& suite) {
  std::vector<std::string> ids;
  for (const auto& p : suite) ids.push_back(p.id);
  return ids;
}

SuiteRun run_suite(const SuiteConfig& c, int cases, std::uint64_t seed, const std::vector<std::string>& only,
                   const SuiteProgress& progress) {
  if (cases < 1) throw InputError("--cases", "must be >= 1, got " + std::to_string(cases));
  const std::vector<Property> suite = make_suite(c);
  for (const auto& id : only) {
    if (std::none_of(suite.begin(), suite.end(), [&](const Property& p) { return p.id == id; })) {
      std::string known;
      for (const auto& p : suite) known += (known.empty() ? "" : ", ") + p.id;
      throw InputError("--only", "no property \"" + id + "\" in the suite of this configuration; known: " + known);
    }
  }
  const std::string region = describe(c);
  SuiteRun out;
  for (const auto& p : suite) {
    if (only.empty() || std::find(only.begin(), only.end(), p.id) != only.end()) out.properties.push_back(p);
  }
  for (std::size_t k = 0; k < out.properties.size(); ++k) {
    const Property& p = out.properties[k];
    if (progress) progress(k, out.properties.size(), p.id);
    out.runs.push_back(run_property(p, cases, seed));
    out.evidence.push_back(to_evidence(p, out.runs.back(), region));
  }
  return out;
}

Verdict suite_verdict(const SuiteRun& run) {
  std::vector<Evidence> gating;
  for (std::size_t k = 0; k < run.properties.size(); ++k)
    if (run.properties[k].gating) gating.push_back(run.evidence[k]);
  return overall(gating);
}

SuiteEvidence run_property_suite(const study::Study& s, int cases, std::uint64_t seed) {
  const SuiteRun run = run_suite(suite_config(s), cases, seed);
  SuiteEvidence out;
  for (std::size_t k = 0; k < run.properties.size(); ++k)
    (run.properties[k].gating ? out.gating : out.claims).push_back(run.evidence[k]);
  return out;
}

}  // namespace afsmc::properties
