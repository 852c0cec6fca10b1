#pragma once
// Tasks run in forked worker processes, for work whose library is not thread-safe (Ipopt's MUMPS keeps
// global state). A call forks a few workers, each a copy of the caller's memory, that take task after task
// over a socket and return each result as bytes; the results come back by task index, so what the caller
// builds from them does not depend on the number of workers or on which one finished first.
//
// Contract for a task: it must not take a lock another thread of the caller may hold (a progress callback,
// std::cout), since only the forking thread exists in the child; it may allocate. A child that fails (a
// crash, an exception, a short result) or a fork that fails is not a missing result: that task is run again
// in the calling process, which gives the same bytes (tasks are deterministic) or the same failure; the
// failed worker takes no more tasks.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace afsmc {

// The number of workers `requested` means: itself when ≥ 1, one per core when 0.
int worker_count(int requested);

struct PoolStats {
  std::size_t in_children = 0;    // tasks whose result came from a worker
  std::size_t rerun_locally = 0;  // tasks run in the caller after their worker failed
  std::size_t run_locally = 0;    // tasks no worker took (the forks failed or every worker had failed)
};

// Runs task(0) .. task(n-1), at most `workers` at a time (in the calling process when workers ≤ 1 or
// n ≤ 1), and returns their results in index order. `finished(i)` is called in the calling process as
// each result arrives (progress).
std::vector<std::string> run_in_processes(std::size_t n, int workers,
                                          const std::function<std::string(std::size_t)>& task,
                                          const std::function<void(std::size_t)>& finished = {},
                                          PoolStats* stats = nullptr);

// Bytes of plain values, for task results.
class ByteWriter {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(const std::string& s) {
    u64(s.size());
    bytes_.append(s);
  }
  void f64s(const std::vector<double>& v) {
    u64(v.size());
    for (double x : v) f64(x);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

// Reads what ByteWriter wrote; throws std::runtime_error past the end.
class ByteReader {
 public:
  explicit ByteReader(const std::string& b) : b_(b) {}
  std::uint64_t u64();
  double f64();
  std::string str();
  std::vector<double> f64s();
  bool at_end() const { return pos_ == b_.size(); }

 private:
  void raw(void* p, std::size_t n);
  const std::string& b_;
  std::size_t pos_ = 0;
};

}  // namespace afsmc
