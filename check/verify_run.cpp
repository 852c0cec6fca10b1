#include "check/verify_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

namespace afsmc::check {

namespace {

using certify::Box;
using certify::TreeNode;

struct Leaf {
  std::size_t node = 0;
  Box box;
  std::vector<int> face;
  TreeNode::Kind kind = TreeNode::Kind::Open;
  double bound = 0.0;
};

// The box with the face's variables fixed at their ends; false (and why) for a face that names a variable
// of zero width or one twice.
bool face_box(const Box& box, const std::vector<int>& face, Box& out, std::string& why) {
  out = box;
  std::vector<bool> seen(box.size(), false);
  for (int f : face) {
    const std::size_t j = static_cast<std::size_t>(std::abs(f) - 1);
    if (j >= box.size() || seen[j] || !(box.hi[j] > box.lo[j])) {
      why = "face variable " + std::to_string(f) + " is out of range, repeated or of zero width";
      return false;
    }
    seen[j] = true;
    if (f > 0) out.lo[j] = out.hi[j];
    else out.hi[j] = out.lo[j];
  }
  return true;
}

// The leaves with their boxes, rebuilt from the root and the cuts; false (and why) for a malformed tree.
bool rebuild(const certify::RunLog& run, std::vector<Leaf>& leaves, std::string& why) {
  if (run.nodes.empty()) {
    why = "no tree";
    return false;
  }
  std::vector<bool> visited(run.nodes.size(), false);
  std::vector<std::pair<std::size_t, Box>> stack{{0, run.root}};
  std::size_t seen = 0;
  while (!stack.empty()) {
    auto [i, box] = std::move(stack.back());
    stack.pop_back();
    if (i >= run.nodes.size() || visited[i]) {
      why = "node " + std::to_string(i) + " is missing or reached twice";
      return false;
    }
    visited[i] = true;
    ++seen;
    const TreeNode& n = run.nodes[i];
    if (n.kind != TreeNode::Kind::Split) {
      leaves.push_back({i, box, n.face, n.kind, n.bound});
      continue;
    }
    Box f;
    if (!face_box(box, n.face, f, why)) {
      why = "node " + std::to_string(i) + ": " + why;
      return false;
    }
    const std::size_t j = static_cast<std::size_t>(n.variable);
    if (j >= f.size() || !(f.lo[j] < n.at && n.at < f.hi[j])) {
      why = "node " + std::to_string(i) + ": the cut of variable " + std::to_string(n.variable) + " at " +
            std::to_string(n.at) + " is not inside its side";
      return false;
    }
    Box l = f, r = f;
    l.hi[j] = n.at;
    r.lo[j] = n.at;
    if (n.left < 0 || n.right < 0) {
      why = "node " + std::to_string(i) + ": a split without two children";
      return false;
    }
    stack.emplace_back(static_cast<std::size_t>(n.right), std::move(r));
    stack.emplace_back(static_cast<std::size_t>(n.left), std::move(l));
  }
  if (seen != run.nodes.size()) {
    why = std::to_string(run.nodes.size() - seen) + " nodes are not part of the tree";
    return false;
  }
  return true;
}

struct Tally {
  std::size_t evaluations = 0, subdivided = 0, monotone = 0;
};

enum class Claim { AtMost, Misses };  // f ≤ bound over box ∩ D; box ∩ D empty

// The widest side weighted by the slope's magnitude (the widest side when there are no slopes).
std::size_t split_variable(const Box& box, const Enclosed& e) {
  std::size_t best = box.size();
  double score = -1.0;
  for (std::size_t j = 0; j < box.size(); ++j) {
    const double w = box.hi[j] - box.lo[j];
    if (!(w > 0)) continue;
    const double m = box.lo[j] + 0.5 * w;
    if (!(m > box.lo[j] && m < box.hi[j])) continue;
    double s = w;
    if (e.smear.size() == box.size()) {
      s = e.smear[j] > 0 ? e.smear[j] : 1e-300 * w;  // a side the function does not depend on: last
    } else if (e.slope.size() == box.size() && e.slope[j].finite()) {
      s = std::max(std::abs(e.slope[j].lower()), std::abs(e.slope[j].upper())) * w;
      if (s == 0.0) s = 1e-300 * w;
    }
    if (s > score) {
      score = s;
      best = j;
    }
  }
  return best;
}

bool monotone_towards(const Enclosed& e, const std::vector<int>& face) {
  if (e.side != Side::Inside || e.slope.empty()) return false;
  for (int f : face) {
    const std::size_t j = static_cast<std::size_t>(std::abs(f) - 1);
    if (j >= e.slope.size()) return false;
    if (f > 0 && !(e.slope[j].lower() >= 0)) return false;  // non-decreasing: the sup is at the upper end
    if (f < 0 && !(e.slope[j].upper() <= 0)) return false;
  }
  return true;
}

bool prove(const Function& fn, const Box& box, const std::vector<int>& face, Claim claim, double bound, int& parts,
           Tally& t, std::string& found) {
  const Enclosed e = fn.over(box);
  ++t.evaluations;
  if (e.ok && e.side == Side::Outside) return true;
  if (claim == Claim::AtMost && e.ok && e.value.upper() <= bound) return true;
  if (claim == Claim::AtMost && e.ok && !face.empty() && monotone_towards(e, face)) {
    Box f;
    std::string why;
    if (face_box(box, face, f, why)) {
      const Enclosed ef = fn.over(f);
      ++t.evaluations;
      if (ef.ok && ef.value.upper() <= bound) {
        ++t.monotone;
        return true;
      }
    }
  }
  const std::size_t j = split_variable(box, e);
  if (parts <= 0 || j >= box.size()) {
    std::ostringstream o;
    o.precision(17);
    if (!e.ok) o << "no finite enclosure";
    else if (claim == Claim::Misses) o << "the box is not shown to miss D (" << e.value.text() << ")";
    else o << "f over the box in " << e.value.text() << ", above " << bound;
    found = o.str();
    return false;
  }
  --parts;
  ++t.subdivided;
  const double at = box.lo[j] + 0.5 * (box.hi[j] - box.lo[j]);
  Box l = box, r = box;
  l.hi[j] = at;
  r.lo[j] = at;
  // A face claim holds for the parts too (a monotone function on the leaf is monotone on its parts); it is
  // re-proven on each.
  std::vector<int> sub;
  for (int f : face)
    if (static_cast<std::size_t>(std::abs(f) - 1) != j) sub.push_back(f);
  return prove(fn, l, sub, claim, bound, parts, t, found) && prove(fn, r, sub, claim, bound, parts, t, found);
}

// The run's boxes against the function and the certificate: the run must cover exactly the box the
// certificate's rule needs, else its leaves prove something of another box.
bool covers_expected(const certify::RunLog& run, std::size_t n, const Box& expected_covers, std::string& problem) {
  if (run.root.size() != n || run.covers.size() != n || expected_covers.size() != n) {
    problem =
        "the run's boxes have " + std::to_string(run.root.size()) + " variables, the function " + std::to_string(n);
    return false;
  }
  for (std::size_t j = 0; j < n; ++j)
    if (run.covers.lo[j] != expected_covers.lo[j] || run.covers.hi[j] != expected_covers.hi[j]) {
      problem = "the run does not cover the box the certificate needs: variable " + std::to_string(j) + " is [" +
                std::to_string(run.covers.lo[j]) + ", " + std::to_string(run.covers.hi[j]) + "], expected [" +
                std::to_string(expected_covers.lo[j]) + ", " + std::to_string(expected_covers.hi[j]) + "]";
      return false;
    }
  return true;
}

// The root is the covered box, some variables fixed at its centre (the engine's frozen, inert variables);
// false (and why) for a root variable that is neither.
bool frozen_variables(const certify::RunLog& run, std::vector<bool>& frozen, std::string& problem) {
  const std::size_t n = run.covers.size();
  const std::vector<double> centre = run.covers.centre();
  frozen.assign(n, false);
  for (std::size_t j = 0; j < n; ++j) {
    if (run.root.lo[j] == run.covers.lo[j] && run.root.hi[j] == run.covers.hi[j]) continue;
    if (run.root.lo[j] == centre[j] && run.root.hi[j] == centre[j]) {
      frozen[j] = true;
      continue;
    }
    problem = "the root box's variable " + std::to_string(j) + " is neither the covered range nor its centre";
    return false;
  }
  return true;
}

// The frozen variables span their whole range again in every leaf, so that their inertness is re-proven too.
void unfreeze(std::vector<Leaf>& leaves, const std::vector<bool>& frozen, const Box& covers) {
  for (Leaf& l : leaves)
    for (std::size_t j = 0; j < frozen.size(); ++j)
      if (frozen[j]) {
        l.box.lo[j] = covers.lo[j];
        l.box.hi[j] = covers.hi[j];
      }
}

// What the run claims as a whole: its proven upper end, the largest bound any leaf claims. Each leaf is
// re-proven against that (a leaf's own, tighter bound is the engine's business: the certificate rests on
// the whole run's), so that only the leaves near the supremum need the checker's enclosures to be tight.
double largest_leaf_bound(const std::vector<Leaf>& leaves) {
  double claimed = -std::numeric_limits<double>::infinity();
  for (const Leaf& l : leaves)
    if (l.kind != TreeNode::Kind::Outside && l.kind != TreeNode::Kind::Missing) claimed = std::max(claimed, l.bound);
  return claimed;
}

struct LeafOutcome {
  bool proven = false;
  std::string found;
  Tally tally;
};

// Every leaf's claim re-proven against `claimed`, in parallel; the outcomes do not depend on the threads
// (only which leaves go unexamined once max_failures have failed).
std::vector<LeafOutcome> prove_leaves(const Function& fn, const std::vector<Leaf>& leaves, double claimed,
                                      const CheckOptions& options) {
  std::vector<LeafOutcome> out(leaves.size());
  std::atomic<std::size_t> next{0}, failed{0};
  auto work = [&] {
    for (std::size_t k = next++; k < leaves.size(); k = next++) {
      const Leaf& l = leaves[k];
      if (failed >= options.max_failures) {  // the run fails anyway: the rest is not worth the time
        out[k].found = "not examined (the run already has " + std::to_string(options.max_failures) + " failed leaves)";
        continue;
      }
      int parts = options.max_parts_per_leaf;
      if (l.kind == TreeNode::Kind::Missing) {
        out[k].found = "the tree has no leaf here: this part of the root box is not covered";
        ++failed;
        continue;
      }
      const Claim claim = l.kind == TreeNode::Kind::Outside ? Claim::Misses : Claim::AtMost;
      if (claim == Claim::AtMost && std::isinf(claimed) && claimed > 0) {
        out[k].proven = true;  // +inf bounds everything (an open leaf the run knows nothing of)
        continue;
      }
      out[k].proven = prove(fn, l.box, l.face, claim, claimed, parts, out[k].tally, out[k].found);
      if (!out[k].proven) ++failed;
    }
    flint_cleanup();  // Arb's caches of this thread
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(leaves.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return out;
}

// The leaves' outcomes into the check, in tree order: the counts by kind, the leaves not re-proven, and
// below a threshold every closed leaf's own bound strictly below it; true when the run certifies `below`.
bool record_leaves(const certify::RunLog& run, const std::vector<Leaf>& leaves, const std::vector<LeafOutcome>& out,
                   double claimed, RunCheck& rc) {
  bool below_ok = run.below;
  for (std::size_t k = 0; k < leaves.size(); ++k) {
    const Leaf& l = leaves[k];
    rc.evaluations += out[k].tally.evaluations;
    rc.subdivided += out[k].tally.subdivided;
    rc.monotone += out[k].tally.monotone;
    std::ostringstream claim;
    claim.precision(17);
    switch (l.kind) {
      case TreeNode::Kind::Outside:
        ++rc.outside;
        claim << "outside D";
        break;
      case TreeNode::Kind::Closed:
        ++rc.closed;
        claim << "closed (bound " << l.bound << "): f <= " << claimed;
        break;
      case TreeNode::Kind::Missing:
        claim << "a leaf of the cover";
        below_ok = false;
        break;
      default:
        ++rc.open;
        claim << "open (bound " << l.bound << "): f <= " << claimed;
        below_ok = false;  // an undecided leaf certifies nothing below a threshold
        break;
    }
    if (!out[k].proven) rc.failures.push_back({l.node, l.box, claim.str(), out[k].found});
    if (run.below && l.kind == TreeNode::Kind::Closed && !(l.bound < run.threshold)) {
      below_ok = false;
      std::ostringstream f;
      f.precision(17);
      f << "the leaf's bound " << l.bound << " is not below the threshold " << run.threshold;
      rc.failures.push_back({l.node, l.box, claim.str(), f.str()});
    }
  }
  return below_ok;
}

}  // namespace

std::string box_text(const Box& b) {
  std::ostringstream o;
  o.precision(17);
  o << "[";
  for (std::size_t j = 0; j < b.size(); ++j) o << (j ? ", " : "") << "[" << b.lo[j] << ", " << b.hi[j] << "]";
  o << "]";
  return o.str();
}

RunCheck verify_run(const certify::RunLog& run, const Function& fn, const Box& expected_covers,
                    const CheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RunCheck rc;
  std::vector<bool> frozen;
  std::vector<Leaf> leaves;
  if (!covers_expected(run, fn.variables, expected_covers, rc.problem) || !frozen_variables(run, frozen, rc.problem) ||
      !rebuild(run, leaves, rc.problem)) {
    rc.well_formed = false;
    return rc;
  }
  unfreeze(leaves, frozen, run.covers);
  rc.leaves = leaves.size();
  double claimed = largest_leaf_bound(leaves);
  if (!(run.upper >= claimed)) {
    std::ostringstream o;
    o.precision(17);
    o << "the run reports the proven upper end " << run.upper << ", below the largest bound " << claimed
      << " of its own leaves";
    rc.failures.push_back({0, run.root, "the run's proven upper end", o.str()});
  }
  // Over the covered box the claim carries the frozen variables' slack.
  if (run.slack > 0 && std::isfinite(claimed)) claimed = (Ball(claimed) + Ball(run.slack)).upper();
  std::vector<LeafOutcome> out;
  if (options.trust_leaves_for_rule_tests)
    for (const Leaf& l : leaves) out.push_back({l.kind != TreeNode::Kind::Missing, "a gap in the cover", {}});
  else out = prove_leaves(fn, leaves, claimed, options);
  const bool below_ok = record_leaves(run, leaves, out, claimed, rc);
  rc.upper = claimed;
  rc.certified_below = below_ok && rc.all_proven();
  rc.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rc;
}

}  // namespace afsmc::check
