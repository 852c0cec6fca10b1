#pragma once
// Ipopt 3.11 (Debian 12's) times every step of its algorithm for its timing statistics: each start and end
// of its TimedTasks calls CpuTime() and SysTime(), each a getrusage(2) system call, several hundred per
// iteration. The statistics cannot be switched off before Ipopt 3.12 (option timing_statistics) and this
// project never reads them (it sets no max_cpu_time either), yet the calls were a quarter of the CPU time
// of the searches (perf: `afsmc gate --quick` 39.8 s CPU, of which getrusage and its kernel work ≈ 25 %).
//
// While an IpoptClockScope is alive on a thread, getrusage(2) called on that thread answers from the
// monotonic clock (vDSO, no system call): ru_utime = the clock, every other field 0. Everywhere else (other
// threads, outside a solve) it is the real system call. The definition in ipopt_clock.cpp replaces libc's
// getrusage for the whole executable (the dynamic linker binds libipopt's reference to it), which is why
// it must forward faithfully outside a scope.
namespace afsmc::proofs {

class IpoptClockScope {
 public:
  explicit IpoptClockScope(bool substitute = true);
  ~IpoptClockScope();
  IpoptClockScope(const IpoptClockScope&) = delete;
  IpoptClockScope& operator=(const IpoptClockScope&) = delete;

 private:
  bool previous_;
};

// Whether getrusage on this thread is answered by the monotonic clock now, and how many calls on this
// thread it has answered so (for tests and benchmarks).
bool ipopt_clock_substituted();
unsigned long long ipopt_clock_answers();

}  // namespace afsmc::proofs
