#pragma once
// A step of collect() that must not take the whole report down when it throws: anything but bad input
// (InputError, which the CLI turns into exit 2) becomes one INCONCLUSIVE evidence that names the step and
// the exception, so that the gate fails closed (exit 1) instead of the process ending with exit 70.
#include <exception>
#include <string>

#include "campaign/results.hpp"
#include "common/errors.hpp"

namespace afsmc::campaign {

template <class Fn>
EvidenceGroup guarded_group(const std::string& key, const std::string& title, bool gating, Fn&& fn) {
  try {
    return fn();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& ex) {
    Evidence e = make_evidence(key + ".error", "—", {}, "the step " + key + " ran to its end");
    e.verdict = Verdict::Inconclusive;
    e.notes.push_back(std::string("the step threw: ") + ex.what());
    return EvidenceGroup{key, title, gating, {e}};
  }
}

}  // namespace afsmc::campaign
