#include "certify/shared_run.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "common/bits_hex.hpp"
#include "common/process_pool.hpp"
#include "proofs/search_ledger.hpp"

namespace afsmc::certify {

namespace {

void append_all(std::string& k, const char* label, const std::vector<double>& v) {
  k.append(" | ").append(label);
  for (double x : v) k.append(" ").append(bits_hex(x));
}

// The enclosure of the whole box and the value at its centre (an enclosure or a point that throws: a
// fingerprint of its own, NaN).
std::vector<double> fingerprint(const Problem& p) {
  std::vector<double> f(6, std::nan(""));
  try {
    const BoxEnclosure e = p.enclose(p.box);
    f[0] = e.ok ? 1.0 : 0.0;
    f[1] = static_cast<double>(e.domain);
    f[2] = e.value.lower();
    f[3] = e.value.upper();
  } catch (...) {}
  try {
    const PointValue v = p.point(p.box.centre());
    f[4] = (v.ok ? 1.0 : 0.0) + (v.in_domain ? 2.0 : 0.0);
    f[5] = v.value;
  } catch (...) {}
  return f;
}

bool any_nan(const std::vector<double>& v) {
  for (double x : v)
    if (std::isnan(x)) return true;
  return false;
}

// The key of a run whose fingerprint is `root`.
std::string key_of(const Problem& p, const RunSpec& spec, const Budget& b, const std::vector<double>& root) {
  std::string k = std::string("bb ") + spec.mode + " | " + p.name + " | threshold " + bits_hex(spec.threshold) +
                  " floor " + bits_hex(spec.floor) + " | budget " + std::to_string(b.max_boxes) + " " +
                  std::to_string(b.round) + (b.monotonicity ? " monotone" : "");
  append_all(k, "inputs", p.inputs);
  append_all(k, "lo", p.box.lo);
  append_all(k, "hi", p.box.hi);
  append_all(k, "root", root);
  return k;
}

}  // namespace

Result pending_result() {
  Result r;
  r.pending = true;
  r.upper = r.attained = std::nan("");
  r.proven_fraction = std::nan("");
  return r;
}

std::string run_key(const Problem& p, const RunSpec& spec, const Budget& b) {
  return key_of(p, spec, b, fingerprint(p));
}

std::string result_bytes(const Result& r) {
  ByteWriter w;
  w.u64(static_cast<std::uint64_t>(r.outcome));
  w.f64(r.upper);
  w.f64(r.attained);
  w.f64s(r.best_point);
  w.f64s(r.counterexample);
  w.u64(r.violation_box ? 1 : 0);
  if (r.violation_box) {
    w.f64s(r.violation_box->lo);
    w.f64s(r.violation_box->hi);
  }
  w.f64(r.proven_fraction);
  for (std::size_t v : {r.boxes, r.open_boxes, r.unevaluable_boxes}) w.u64(v);
  w.u64((r.time_capped ? 1u : 0u) | (r.budget_exhausted ? 2u : 0u));
  return w.bytes();
}

Result result_from_bytes(const std::string& bytes) {
  ByteReader rd(bytes);
  Result r;
  const std::uint64_t outcome = rd.u64();
  if (outcome > static_cast<std::uint64_t>(Outcome::Inconclusive))
    throw std::runtime_error("branch-and-bound result: unknown outcome");
  r.outcome = static_cast<Outcome>(outcome);
  r.upper = rd.f64();
  r.attained = rd.f64();
  r.best_point = rd.f64s();
  r.counterexample = rd.f64s();
  if (rd.u64() != 0) {
    Box box;
    box.lo = rd.f64s();
    box.hi = rd.f64s();
    r.violation_box = std::move(box);
  }
  r.proven_fraction = rd.f64();
  r.boxes = rd.u64();
  r.open_boxes = rd.u64();
  r.unevaluable_boxes = rd.u64();
  const std::uint64_t flags = rd.u64();
  r.time_capped = (flags & 1u) != 0;
  r.budget_exhausted = (flags & 2u) != 0;
  if (!rd.at_end()) throw std::runtime_error("branch-and-bound result: trailing bytes");
  return r;
}

Result shared_run(const Problem& p, const RunSpec& spec, const Budget& b, const std::function<Result()>& compute) {
  proofs::SearchLedger& ledger = *b.ledger;
  const std::vector<double> root = fingerprint(p);  // an enclosure and a point: once per meeting
  const std::string key = key_of(p, spec, b, root);
  if (const std::string* known = ledger.find(key)) return result_from_bytes(*known);
  const bool tainted =
      ledger.pending() > 0 && (std::isnan(spec.threshold) || std::isnan(spec.floor) || any_nan(p.inputs) ||
                               any_nan(p.box.lo) || any_nan(p.box.hi) || any_nan(root));
  ledger.mark_pending();
  // A run met twice in one walk is computed once, by the owner of its first meeting (the second is pending
  // too: find() reads only the round's starting state).
  if (!tainted && ledger.first_meeting(key) && ledger.owns_next_missing()) ledger.record(key, result_bytes(compute()));
  return pending_result();
}

std::size_t pending_runs(const Budget& b) { return b.ledger ? b.ledger->pending() : 0; }

}  // namespace afsmc::certify
