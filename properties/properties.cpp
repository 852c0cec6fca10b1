#include "properties/properties.hpp"

#include <algorithm>
#include <mutex>

#include "common/errors.hpp"
#include "common/parallel_indices.hpp"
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
                   const SuiteProgress& progress, int threads) {
  if (cases < 1) throw InputError("--cases", "must be >= 1, got " + std::to_string(cases));
  if (threads < 0) throw InputError("--threads", "must be >= 0, got " + std::to_string(threads));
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
  const std::size_t n = out.properties.size();
  out.runs.resize(n);
  out.evidence.resize(n);
  // Each property is a pure function of (configuration, cases, seed), stored at its index: the thread
  // count changes when a property runs, never what it finds. Simulating properties go first, so that
  // the cheap ones fill the threads' ends.
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_partition(order.begin(), order.end(), [&](std::size_t k) { return out.properties[k].simulates; });
  std::size_t started = 0;
  std::mutex progress_mutex;
  for_each_index_parallel(n, threads, [&](std::size_t i) {
    const std::size_t k = order[i];
    const Property& p = out.properties[k];
    if (progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress(started++, n, p.id);
    }
    out.runs[k] = run_property(p, cases, seed);
    out.evidence[k] = to_evidence(p, out.runs[k], region);
  });
  return out;
}

Verdict suite_verdict(const SuiteRun& run) {
  std::vector<Evidence> gating;
  for (std::size_t k = 0; k < run.properties.size(); ++k)
    if (run.properties[k].gating) gating.push_back(run.evidence[k]);
  return overall(gating);
}

SuiteEvidence run_property_suite(const study::Study& s, int cases, std::uint64_t seed, int threads,
                                 const SuiteProgress& progress) {
  const SuiteRun run = run_suite(suite_config(s), cases, seed, {}, progress, threads);
  SuiteEvidence out;
  for (std::size_t k = 0; k < run.properties.size(); ++k)
    (run.properties[k].gating ? out.gating : out.claims).push_back(run.evidence[k]);
  return out;
}

}  // namespace afsmc::properties
