#include "proofs/ipopt_clock.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstring>
#include <ctime>

namespace afsmc::proofs {
void count_ipopt_clock_answer();
namespace {
thread_local bool substituted = false;
thread_local unsigned long long answers = 0;
}  // namespace

IpoptClockScope::IpoptClockScope(bool substitute) : previous_(substituted) { substituted = substitute; }
IpoptClockScope::~IpoptClockScope() { substituted = previous_; }

bool ipopt_clock_substituted() { return substituted; }
unsigned long long ipopt_clock_answers() { return answers; }
void count_ipopt_clock_answer() { ++answers; }

}  // namespace afsmc::proofs

// Replaces libc's getrusage in this executable (see ipopt_clock.hpp).
extern "C" int getrusage(int who, struct rusage* usage) noexcept {
  if (!afsmc::proofs::ipopt_clock_substituted()) return static_cast<int>(::syscall(SYS_getrusage, who, usage));
  afsmc::proofs::count_ipopt_clock_answer();
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  std::memset(usage, 0, sizeof *usage);
  usage->ru_utime.tv_sec = now.tv_sec;
  usage->ru_utime.tv_usec = now.tv_nsec / 1000;
  return 0;
}
