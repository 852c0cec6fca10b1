#include "proofs/ipopt_clock.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstring>
#include <ctime>

namespace afsmc::proofs {
namespace {

thread_local bool substituted = false;
thread_local unsigned long long answers = 0;

// The answer inside a scope, or false outside one (then the caller makes the system call).
bool answer_from_clock(rusage* usage) {
  if (!substituted) return false;
  ++answers;
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  std::memset(usage, 0, sizeof *usage);
  usage->ru_utime.tv_sec = now.tv_sec;
  usage->ru_utime.tv_usec = now.tv_nsec / 1000;
  return true;
}

}  // namespace

IpoptClockScope::IpoptClockScope(bool substitute) : previous_(substituted) { substituted = substitute; }
IpoptClockScope::~IpoptClockScope() { substituted = previous_; }

bool ipopt_clock_substituted() { return substituted; }
unsigned long long ipopt_clock_answers() { return answers; }

}  // namespace afsmc::proofs

// Replaces libc's getrusage in this executable (see ipopt_clock.hpp).
extern "C" int getrusage(int who, struct rusage* usage) noexcept {
  if (afsmc::proofs::answer_from_clock(usage)) return 0;
  return static_cast<int>(::syscall(SYS_getrusage, who, usage));
}
