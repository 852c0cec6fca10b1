#include "certify/proof_log.hpp"

#include <algorithm>

namespace afsmc::certify {

void ProofRecorder::add(const std::string& certificate, RunLog log) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it =
      std::find_if(sections_.begin(), sections_.end(), [&](const Section& s) { return s.certificate == certificate; });
  if (it == sections_.end()) it = sections_.insert(sections_.end(), Section{certificate, {}});
  it->runs.push_back(std::move(log));
}

std::vector<RunLog> ProofRecorder::runs_of(const std::string& certificate) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const Section& s : sections_)
    if (s.certificate == certificate) return s.runs;
  return {};
}

std::vector<ProofRecorder::Section> ProofRecorder::sections() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return sections_;
}

}  // namespace afsmc::certify
