// common/process_pool: results in index order whatever the number of workers, and a failed child is
// rerun in the caller instead of becoming a missing or wrong result.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "common/process_pool.hpp"

using namespace afsmc;

namespace {

std::string square_bytes(std::size_t i) {
  ByteWriter w;
  w.u64(i * i);
  w.f64(0.1 * static_cast<double>(i));
  w.str("task " + std::to_string(i));
  w.f64s({1.0 / 3.0, -0.0, static_cast<double>(i)});
  return w.bytes();
}

}  // namespace

TEST_CASE("run_in_processes returns the results in task order for 1, 2, 3 and 8 workers") {
  const std::vector<std::string> one = run_in_processes(11, 1, square_bytes);
  REQUIRE(one.size() == 11);
  for (std::size_t i = 0; i < one.size(); ++i) CHECK(one[i] == square_bytes(i));
  for (int workers : {2, 3, 8}) {
    PoolStats stats;
    std::vector<std::size_t> order;
    const std::vector<std::string> many = run_in_processes(
        11, workers, square_bytes, [&](std::size_t i) { order.push_back(i); }, &stats);
    INFO("workers " << workers);
    CHECK(many == one);
    CHECK(stats.in_children == 11);
    CHECK(stats.rerun_locally + stats.run_locally == 0);
    CHECK(order.size() == 11);  // every task reported finished once
  }
}

TEST_CASE("a child that crashes or throws is rerun in the calling process") {
  const pid_t parent = ::getpid();
  auto flaky = [parent](std::size_t i) {
    if (::getpid() != parent && i == 2) ::_exit(3);                         // dies in the child
    if (::getpid() != parent && i == 4) throw std::runtime_error("fails");  // throws in the child
    return square_bytes(i);
  };
  PoolStats stats;
  const std::vector<std::string> r = run_in_processes(6, 2, flaky, {}, &stats);
  for (std::size_t i = 0; i < r.size(); ++i) CHECK(r[i] == square_bytes(i));
  CHECK(stats.rerun_locally == 2);  // the two that failed, each in its worker, which then stops
  CHECK(stats.in_children + stats.rerun_locally + stats.run_locally == 6);
  CHECK(stats.in_children >= 3);  // tasks 0, 1 and 3 at least came from workers
}

TEST_CASE("ByteReader reads what ByteWriter wrote and refuses to read past the end") {
  const std::string b = square_bytes(5);
  ByteReader r(b);
  CHECK(r.u64() == 25);
  CHECK(r.f64() == 0.5);
  CHECK(r.str() == "task 5");
  const std::vector<double> v = r.f64s();
  REQUIRE(v.size() == 3);
  CHECK(v[0] == 1.0 / 3.0);
  CHECK(std::signbit(v[1]));
  CHECK(r.at_end());
  CHECK_THROWS_AS(r.u64(), std::runtime_error);
  const std::string cut = b.substr(0, b.size() - 4);
  ByteReader short_reader(cut);
  short_reader.u64();
  short_reader.f64();
  short_reader.str();
  CHECK_THROWS_AS(short_reader.f64s(), std::runtime_error);
}

TEST_CASE("worker_count: a given count is kept, 0 is one per core") {
  CHECK(worker_count(3) == 3);
  CHECK(worker_count(1) == 1);
  CHECK(worker_count(0) >= 1);
}
