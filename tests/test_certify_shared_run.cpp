// Branch-and-bound runs shared by N shards in rounds (certify/shared_run.hpp): the run assembled from the
// ledger is the run computed alone, bit for bit; each shard computes its share of the runs a walk meets;
// the key tells apart runs built from other values; a run whose inputs come from a pending run, or met a
// second time in one walk, is not computed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "campaign/study_systems.hpp"
#include "certify/branch_bound.hpp"
#include "certify/reaching.hpp"
#include "certify/shared_run.hpp"
#include "common/evidence_json.hpp"
#include "proofs/search_ledger.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

// f(x) = a x0² + x1 over [−1, 1] × [−0.5, 0.5] (sup a + 0.5); `a` declared as the problem's input.
Problem scaled_bowl(double a, bool declare = true) {
  Problem p;
  p.name = "a x0^2 + x1";
  p.box = Box{{-1.0, -0.5}, {1.0, 0.5}};
  if (declare) p.inputs = {a};
  p.enclose = [a](const Box& b) {
    BoxEnclosure e;
    e.ok = true;
    e.value = Interval(a) * boost::numeric::square(b.side(0)) + b.side(1);
    return e;
  };
  p.point = [a](const std::vector<double>& x) { return PointValue{true, true, a * x[0] * x[0] + x[1]}; };
  return p;
}

Budget shared_budget() {
  Budget b;
  b.max_boxes = 400;
  b.threads = 1;
  return b;
}

// One walk: four runs that need nothing of each other, then one built from the first run's bound.
std::vector<Result> shared_walk(Budget b) {
  std::vector<Result> r;
  r.push_back(bracket_sup(scaled_bowl(1.0), 1e-3, b));
  r.push_back(prove_below(scaled_bowl(1.0), 1.6, b));
  r.push_back(prove_below(scaled_bowl(2.0), 1.0, b));  // fails: sup 2.5
  r.push_back(bracket_sup(scaled_bowl(0.5), 1e-2, b, 0.9));
  r.push_back(prove_below(scaled_bowl(r[0].upper), 2.0, b));
  return r;
}

// `walk(ledger)` in rounds of n shards until a reader of the merged entries finds nothing pending; the
// reader's walk, the rounds it took and the entries it did not ask for.
template <class Walk>
auto in_rounds(int n, const Walk& walk, int& rounds, std::size_t& unused) {
  std::map<std::string, std::string> state;
  for (rounds = 0;; ++rounds) {
    proofs::SearchLedger reader(state, ShardSpec{1, 1}, false);
    auto assembled = walk(&reader);
    if (reader.pending() == 0) {
      unused = reader.unused();
      return assembled;
    }
    REQUIRE(rounds < 12);
    std::map<std::string, std::string> next = state;
    for (int k = 1; k <= n; ++k) {
      proofs::SearchLedger ledger(state, ShardSpec{k, n}, true);
      walk(&ledger);
      for (const auto& [key, bytes] : ledger.entries()) next.emplace(key, bytes);
    }
    state = next;
  }
}

}  // namespace

TEST_CASE("branch-and-bound runs shared by 1, 2 or 3 shards in rounds are the runs computed alone, bit for bit",
          "[certify][shared]") {
  const std::vector<Result> alone = shared_walk(shared_budget());
  for (const int n : {1, 2, 3}) {
    INFO("N = " << n);
    std::map<std::string, std::string> state;
    int rounds = 0;
    for (;; ++rounds) {
      REQUIRE(rounds < 5);
      proofs::SearchLedger reader(state, ShardSpec{1, 1}, false);
      Budget rb = shared_budget();
      rb.ledger = &reader;
      const std::vector<Result> assembled = shared_walk(rb);
      if (reader.pending() == 0) {
        for (std::size_t i = 0; i < alone.size(); ++i) {
          CHECK_FALSE(assembled[i].pending);
          CHECK(result_bytes(assembled[i]) == result_bytes(alone[i]));
        }
        CHECK(reader.unused() == 0);
        break;
      }
      std::map<std::string, std::string> next = state;
      for (int k = 1; k <= n; ++k) {
        proofs::SearchLedger ledger(state, ShardSpec{k, n}, true);
        Budget b = shared_budget();
        b.ledger = &ledger;
        shared_walk(b);
        const std::size_t mine = ledger.entries().size() - state.size();
        // Round 1 meets the four independent runs: each shard computes its share; the fifth waits for the
        // first one's bound (NaN while it is pending).
        if (rounds == 0) CHECK(mine == static_cast<std::size_t>((4 - k) / n + 1));
        for (const auto& [key, bytes] : ledger.entries()) next.emplace(key, bytes);
      }
      state = next;
    }
    CHECK(rounds == 2);
  }
  // What the walk decides on is there: the failing run's counterexample and the bracket's point.
  CHECK(alone[2].outcome != Outcome::Certified);
  CHECK(alone[1].outcome == Outcome::Certified);
}

TEST_CASE("a shared run's key tells apart runs built from other values", "[certify][shared]") {
  const Budget b = shared_budget();
  const std::string base = run_key(scaled_bowl(1.0), {"below", 1.6, -INFINITY}, b);
  CHECK(run_key(scaled_bowl(1.0), {"below", 1.6, -INFINITY}, b) == base);
  CHECK(run_key(scaled_bowl(1.0), {"below", 1.7, -INFINITY}, b) != base);  // threshold
  CHECK(run_key(scaled_bowl(1.0), {"sup", 1.6, -INFINITY}, b) != base);    // mode
  CHECK(run_key(scaled_bowl(1.0), {"below", 1.6, 0.0}, b) != base);        // floor
  Budget more = b;
  more.max_boxes = 401;
  CHECK(run_key(scaled_bowl(1.0), {"below", 1.6, -INFINITY}, more) != base);  // budget
  Budget capped = b;
  capped.max_seconds = 5.0;  // the wall-clock cap is not part of a run's identity
  CHECK(run_key(scaled_bowl(1.0), {"below", 1.6, -INFINITY}, capped) == base);
  Problem other_box = scaled_bowl(1.0);
  other_box.box.hi[1] = 0.4;
  CHECK(run_key(other_box, {"below", 1.6, -INFINITY}, b) != base);                 // box
  CHECK(run_key(scaled_bowl(1.0 + 1e-15), {"below", 1.6, -INFINITY}, b) != base);  // an input, by its bits
  // An undeclared value is caught by the fingerprint where it shows in the root box's enclosure or the
  // centre's value...
  CHECK(run_key(scaled_bowl(3.0, false), {"below", 1.6, -INFINITY}, b) !=
        run_key(scaled_bowl(1.0, false), {"below", 1.6, -INFINITY}, b));
  // ...and not where it does not: a constant that only matters inside the box must be declared.
  auto with_inner_constant = [](double c, bool declare) {
    Problem p = scaled_bowl(1.0);
    if (declare) p.inputs.push_back(c);
    p.enclose = [c](const Box& box) {
      BoxEnclosure e;
      e.ok = true;
      const bool root = box.lo[0] == -1.0 && box.hi[0] == 1.0;
      e.value = root ? Interval(-0.5, 1.5) : Interval(c) * boost::numeric::square(box.side(0)) + box.side(1);
      return e;
    };
    return p;
  };
  CHECK(run_key(with_inner_constant(1.0, false), {"below", 1.6, -INFINITY}, b) ==
        run_key(with_inner_constant(2.0, false), {"below", 1.6, -INFINITY}, b));
  CHECK(run_key(with_inner_constant(1.0, true), {"below", 1.6, -INFINITY}, b) !=
        run_key(with_inner_constant(2.0, true), {"below", 1.6, -INFINITY}, b));
}

TEST_CASE("a shared run with inputs from a pending run, or met twice in a walk, is not computed again",
          "[certify][shared]") {
  proofs::SearchLedger ledger({}, ShardSpec{1, 1}, true);
  Budget b = shared_budget();
  b.ledger = &ledger;
  const Result first = bracket_sup(scaled_bowl(1.0), 1e-3, b);
  CHECK(first.pending);
  CHECK(std::isnan(first.upper));
  CHECK(ledger.entries().size() == 1);  // computed: this shard's share
  const Result again = bracket_sup(scaled_bowl(1.0), 1e-3, b);
  CHECK(again.pending);
  CHECK(ledger.entries().size() == 1);  // the same run: not computed twice
  const Result tainted = prove_below(scaled_bowl(first.upper), 2.0, b);
  CHECK(tainted.pending);
  CHECK(ledger.entries().size() == 1);  // its input is the pending run's NaN
  // Met twice by two shards: the first meeting's owner computes it, the second meeting takes no share, so
  // the next run goes to the other shard in both (their counts of the walk stay the same).
  std::map<std::string, std::string> both;
  for (int k = 1; k <= 2; ++k) {
    proofs::SearchLedger shard({}, ShardSpec{k, 2}, true);
    Budget sb = shared_budget();
    sb.ledger = &shard;
    bracket_sup(scaled_bowl(1.0), 1e-3, sb);
    bracket_sup(scaled_bowl(1.0), 1e-3, sb);
    prove_below(scaled_bowl(2.0), 1.0, sb);
    CHECK(shard.entries().size() == 1);
    for (const auto& [key, bytes] : shard.entries()) CHECK(both.emplace(key, bytes).second);
  }
  CHECK(both.size() == 2);
  // With nothing pending before it, a run with a NaN input is computed (the engine then decides).
  proofs::SearchLedger fresh({}, ShardSpec{1, 1}, true);
  b.ledger = &fresh;
  prove_below(scaled_bowl(std::nan("")), 2.0, b);
  CHECK(fresh.entries().size() == 1);
}

TEST_CASE("a shared run's result reads back bit for bit, the violation box and non-finite figures included",
          "[certify][shared]") {
  Result r;
  r.outcome = Outcome::ViolationBox;
  r.upper = INFINITY;
  r.attained = -0.0;
  r.best_point = {1.0, std::nan("")};
  r.counterexample = {0.25, -1e-300};
  r.violation_box = Box{{0.0, 1.0}, {0.5, 2.0}};
  r.proven_fraction = 0.125;
  r.boxes = 7;
  r.open_boxes = 3;
  r.unevaluable_boxes = 1;
  r.budget_exhausted = true;
  const Result back = result_from_bytes(result_bytes(r));
  CHECK(result_bytes(back) == result_bytes(r));
  REQUIRE(back.violation_box);
  CHECK(back.violation_box->hi == r.violation_box->hi);
  CHECK(back.budget_exhausted);
  CHECK_FALSE(back.time_capped);
  CHECK(std::signbit(back.attained));
  CHECK_THROWS(result_from_bytes(result_bytes(r) + "x"));
  CHECK_THROWS(result_from_bytes(result_bytes(r).substr(0, 10)));
}

TEST_CASE("the default study's trajectory sets shared by 2 shards: the evidence computed alone, no run left unused",
          "[certify][shared]") {
  // R.invariant certifies at the largest scale, so a walk that went on past a pending attempt (to scale 1, as
  // if the largest one failed) would compute 9 face runs nobody asks for. It does so at 1 000 boxes per run as
  // at the default 20 000 (R.sampled does not: INCONCLUSIVE here), in 0.4x the time.
  study::Study s = study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/default.toml");
  s.certify.max_boxes = 1000;
  const proofs::ProofSystem sys = campaign::proof_system(s);
  auto texts = [](const TrajectorySets& t) {
    std::vector<std::string> out;
    for (const Evidence& e : t.evidence) out.push_back(evidence_lossless(e).dump());
    return out;
  };
  const TrajectorySets alone = certify_trajectory_sets(sys, s.certify);
  REQUIRE(alone.set_certified);
  const auto invariant = std::find_if(alone.evidence.begin(), alone.evidence.end(),
                                      [](const Evidence& e) { return e.id == "R.invariant"; });
  REQUIRE(invariant != alone.evidence.end());
  REQUIRE(invariant->figures.at("scale") == invariant->figures.at("largest_scale"));
  int rounds = 0;
  std::size_t unused = 1;
  const TrajectorySets shared = in_rounds(
      2, [&](proofs::SearchLedger* l) { return certify_trajectory_sets(sys, s.certify, {}, {}, {}, l); }, rounds,
      unused);
  CHECK(texts(shared) == texts(alone));
  CHECK(unused == 0);
  CHECK(rounds >= 3);  // reaching and the largest scale; then settling; then the hold's bounds
}

TEST_CASE("the default study's certificates C.* shared by 3 shards: the evidence computed alone, in rounds",
          "[certify][shared]") {
  // μ, β1, β2 first, then (9) and (10) on their proven ends (the relaxation of (10) on the hull of s), then
  // the decrease composed from them: each step waits for the runs it is built from.
  const study::Study s = study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/default.toml");
  const proofs::ProofSystem sys = campaign::proof_system(s);
  auto texts = [](const std::vector<Evidence>& v) {
    std::vector<std::string> out;
    for (const Evidence& e : v) out.push_back(evidence_lossless(e).dump());
    return out;
  };
  auto figure = [](const std::vector<Evidence>& v, const std::string& id, const std::string& name) {
    for (const Evidence& e : v)
      if (e.id == id) return e.figures.at(name);
    FAIL("no " << id);
    return 0.0;
  };
  // The searched constants as the proof chain passes them (here: what the certificates attain, as where
  // the searches find the suprema). β2's joints each prune against the best value attained before them, so
  // without a search that value comes from the joints before, and a joint computed in the same round as
  // they are used a floor the final walk does not: those runs are computed again.
  const std::vector<Evidence> unsearched = certify_obligations(sys, s.certify, SearchedConstants{});
  SearchedConstants searched;
  searched.m_min = figure(unsearched, "C.O5.lambda_min", "attained");
  searched.mu = figure(unsearched, "C.O5.mu", "attained");
  searched.beta1 = figure(unsearched, "C.O9.beta1", "attained");
  searched.beta2 = figure(unsearched, "C.O9.beta2", "attained");
  for (const int pieces : {1, 2}) {
    for (const bool with_search : {true, false}) {
      if (pieces > 1 && !with_search) continue;
      INFO("searched constants: " << with_search << ", pieces " << pieces);
      CertifyConfig c = s.certify;
      c.pieces = pieces;
      const SearchedConstants given = with_search ? searched : SearchedConstants{};
      const std::vector<Evidence> alone = certify_obligations(sys, c, given);
      int rounds = 0;
      std::size_t unused = 1;
      const std::vector<Evidence> shared = in_rounds(
          3, [&](proofs::SearchLedger* l) { return certify_obligations(sys, c, given, {}, {}, {}, l); }, rounds,
          unused);
      CHECK(texts(shared) == texts(alone));
      CHECK(rounds >= 3);
      if (with_search) CHECK(unused == 0);
      else CHECK(unused > 0);  // the speculative joints of β2
    }
  }
}

TEST_CASE("a box cut into pieces: breadth-first halves across the widest side, covering the box", "[certify][shared]") {
  const Box box{{-1.0, 0.0, 2.0}, {1.0, 4.0, 2.0}};  // the third side has zero width: never cut
  CHECK(pieces_of(box, 1).size() == 1);
  const std::vector<Box> three = pieces_of(box, 3);
  REQUIRE(three.size() == 3);
  // The first cut halves side 1 (relative widths equal: the lowest index, 0), then each half again.
  CHECK(three[0].lo == std::vector<double>{0.0, 0.0, 2.0});  // the right half, not cut again yet
  CHECK(three[1].hi == std::vector<double>{0.0, 2.0, 2.0});
  CHECK(three[2].lo == std::vector<double>{-1.0, 2.0, 2.0});
  for (const std::size_t n : {2, 4, 7, 16}) {
    const std::vector<Box> p = pieces_of(box, n);
    REQUIRE(p.size() == n);
    double volume = 0.0;
    for (const Box& b : p) {
      volume += b.width(0) * b.width(1) / (2.0 * 4.0);
      CHECK(b.lo[2] == 2.0);
      CHECK(b.hi[2] == 2.0);
    }
    CHECK(volume == Approx(1.0));
  }
  const Box point{{1.0, 2.0}, {1.0, 2.0}};
  CHECK(pieces_of(point, 8).size() == 1);  // nothing to cut
}

TEST_CASE("a run in pieces: certified, failed and bracketed as one run, and shared by shards bit for bit",
          "[certify][shared]") {
  Budget b = shared_budget();
  b.pieces = 4;
  const Result ok = prove_below(scaled_bowl(1.0), 1.6, b);
  CHECK(ok.outcome == Outcome::Certified);
  CHECK(ok.proven_fraction == 1.0);
  CHECK(ok.upper >= 1.5);
  CHECK(ok.upper < 1.6);
  const Result bad = prove_below(scaled_bowl(1.0), 1.2, b);
  REQUIRE((bad.outcome == Outcome::Counterexample || bad.outcome == Outcome::ViolationBox));
  const std::vector<double>& x = bad.counterexample;
  CHECK(x[0] * x[0] + x[1] >= 1.2);
  const Result sup = bracket_sup(scaled_bowl(1.0), 1e-3, b);
  CHECK(sup.outcome == Outcome::Certified);
  CHECK(sup.attained <= 1.5);
  CHECK(sup.upper >= 1.5);
  CHECK(sup.upper - sup.attained <= 1e-3 * 1.5);
  // A sup no piece reaches within the tolerance at a budget of one box each: open, not certified.
  Budget tiny = b;
  tiny.max_boxes = 1;
  CHECK(bracket_sup(scaled_bowl(1.0), 1e-3, tiny).outcome == Outcome::Inconclusive);
  // Sharded: each piece is a run of the ledger.
  const std::vector<Result> alone = shared_walk(b);
  int rounds = 0;
  std::size_t unused = 1;
  const std::vector<Result> shared = in_rounds(
      3,
      [&](proofs::SearchLedger* l) {
        Budget lb = b;
        lb.ledger = l;
        return shared_walk(lb);
      },
      rounds, unused);
  for (std::size_t i = 0; i < alone.size(); ++i) CHECK(result_bytes(shared[i]) == result_bytes(alone[i]));
  CHECK(unused == 0);
  CHECK(rounds == 2);
}
