#include "certify/branch_bound.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <thread>

#include "certify/shared_run.hpp"
#include "common/special_values.hpp"

namespace afsmc::certify {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Certified: return "certified";
    case Outcome::Counterexample: return "counterexample";
    case Outcome::ViolationBox: return "violation box";
    case Outcome::Inconclusive: return "inconclusive";
  }
  return "inconclusive";
}

double relative_width(double attained, double upper) {
  if (!std::isfinite(attained) || !std::isfinite(upper) || attained == 0.0)
    return std::numeric_limits<double>::infinity();
  return (upper - attained) / std::abs(attained);
}

namespace {

// Sides narrower than this fraction of the root's are not split further (the midpoint would not separate).
constexpr double kMinRelativeWidth = 1e-13;

struct Node {
  Box box;
  double priority = kInf;  // an upper bound of f on the box (the parent's), +inf for the root
  double volume = 1.0;     // fraction of the root's volume (zero-width sides excluded)
  std::uint64_t id = 0;
};
// The order of the work list. A sup is bracketed best-first (largest bound first: the bracket's upper end
// is then the first box's bound). Below a threshold every box must close anyway, so the largest boxes go
// first: at a given budget that closes the most volume instead of refining the worst corner alone.
struct Later {
  bool by_volume = false;
  bool operator()(const Node& a, const Node& b) const {
    if (by_volume && a.volume != b.volume) return a.volume < b.volume;
    if (a.priority != b.priority) return a.priority < b.priority;
    return a.id > b.id;
  }
};

struct JobOut {
  BoxEnclosure enc;
  Box box;  // the box enclosed last (the node's, or a face of it after monotonicity)
  std::vector<double> centre;
  PointValue centre_value;
  std::size_t evaluations = 0;
};

BoxEnclosure safe_enclose(const Problem& p, const Box& b) {
  try {
    return p.enclose(b);
  } catch (...) {  // fail closed: an enclosure that throws closes nothing
    return BoxEnclosure{};
  }
}
PointValue safe_point(const Problem& p, const std::vector<double>& x) {
  try {
    PointValue v = p.point(x);
    if (!std::isfinite(v.value)) v.ok = false;
    return v;
  } catch (...) {
    return PointValue{};
  }
}

JobOut run_job(const Problem& p, const Budget& b, const Node& n) {
  JobOut o;
  o.box = n.box;
  o.enc = safe_enclose(p, o.box);
  o.evaluations = 1;
  // Monotonicity: where ∂f/∂x_j has one sign on a box inside D, sup f over the box is on the face at the
  // increasing end, so the box shrinks to that face (it stays inside D, being a subset).
  for (std::size_t pass = 0; b.monotonicity && pass < o.box.size(); ++pass) {
    if (!o.enc.ok || o.enc.domain != Domain::Inside || o.enc.gradient.size() != o.box.size()) break;
    bool reduced = false;
    for (std::size_t j = 0; j < o.box.size(); ++j) {
      if (o.box.width(j) <= 0) continue;
      if (o.enc.gradient[j].lower() > 0) {
        o.box.lo[j] = o.box.hi[j];
        reduced = true;
      } else if (o.enc.gradient[j].upper() < 0) {
        o.box.hi[j] = o.box.lo[j];
        reduced = true;
      }
    }
    if (!reduced) break;
    o.enc = safe_enclose(p, o.box);
    ++o.evaluations;
  }
  o.centre = o.box.centre();
  o.centre_value = safe_point(p, o.centre);
  return o;
}

std::vector<JobOut> run_round(const Problem& p, const Budget& b, const std::vector<Node>& nodes) {
  std::vector<JobOut> out(nodes.size());
  const int threads = std::max(1, std::min<int>(b.threads, static_cast<int>(nodes.size())));
  if (threads == 1) {
    for (std::size_t i = 0; i < nodes.size(); ++i) out[i] = run_job(p, b, nodes[i]);
    return out;
  }
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < nodes.size(); i = next++) out[i] = run_job(p, b, nodes[i]);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return out;
}

class Engine {
 public:
  Engine(const Problem& p, const Budget& b, std::optional<double> below, double tolerance, double floor)
      : p_(p),
        b_(b),
        below_(below),
        tol_(tolerance),
        floor_(floor),
        start_(std::chrono::steady_clock::now()),
        queue_(Later{below.has_value()}) {
    root_width_.resize(p.box.size());
    for (std::size_t j = 0; j < p.box.size(); ++j) root_width_[j] = p.box.width(j);
    if (b.recorder) {
      log_ = std::make_unique<RunLog>();
      log_->role = b.role;
      log_->problem = p.name;
      log_->definition = p.definition;
      log_->below = below.has_value();
      if (below) log_->threshold = *below;
      else log_->tolerance = tolerance;
      log_->floor = floor;
      log_->root = p.box;
      log_->covers = p.covers.value_or(p.box);
      log_->slack = p.slack;
    }
  }

  Result run() {
    queue_.push(Node{p_.box, kInf, 1.0, next_id_++});
    logged(0, kInf);
    while (!stop_) {
      if (queue_.empty()) {
        finish_empty();
        break;
      }
      if (sup_mode() && bracket_closed()) {
        r_.outcome = Outcome::Certified;
        break;
      }
      if (r_.boxes >= b_.max_boxes) {
        r_.budget_exhausted = true;
        break;
      }
      if (b_.max_seconds > 0 && elapsed() >= b_.max_seconds) {
        r_.time_capped = true;
        break;
      }
      std::vector<Node> nodes;
      while (!queue_.empty() && nodes.size() < std::max<std::size_t>(1, b_.round)) {
        nodes.push_back(queue_.top());
        queue_.pop();
      }
      const std::vector<JobOut> outs = run_round(p_, b_, nodes);
      for (std::size_t i = 0; i < nodes.size() && !stop_; ++i) process(nodes[i], outs[i]);
      // A round may overshoot the budget (then it is the last): never more done than the total.
      if (b_.progress) b_.progress(p_.name, "boxes", r_.boxes, std::max(r_.boxes, b_.max_boxes));
      // Nodes of the round left unprocessed after a stop stay open.
      for (std::size_t i = 0; i < nodes.size(); ++i)
        if (!processed_[nodes[i].id]) open_upper_ = std::max(open_upper_, nodes[i].priority);
    }
    finalise();
    // The run's end (done = total): a later run of the same name is timed afresh.
    if (b_.progress && r_.boxes > 0) b_.progress(p_.name, "boxes", r_.boxes, r_.boxes);
    return r_;
  }

 private:
  bool sup_mode() const { return !below_.has_value(); }
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  // Upper bound over what is still open plus what was closed.
  double current_upper() const {
    double u = std::max(closed_upper_, open_upper_);
    u = std::max(u, queue_.max_priority());
    if (r_.unevaluable_boxes > 0) u = kInf;
    if (sup_mode()) u = std::max(u, r_.attained);
    return u;
  }
  // The best value known to be attained: this run's, or the floor given.
  double reference() const { return std::max(r_.attained, floor_); }
  bool bracket_closed() const {
    const double a = reference();
    if (!std::isfinite(a)) return false;
    const double u = current_upper();
    return std::isfinite(u) && u - a <= tol_ * std::abs(a);
  }
  void finish_empty() {
    if (r_.unevaluable_boxes > 0) return;  // stays INCONCLUSIVE
    if (sup_mode()) {
      if (std::isfinite(reference())) r_.outcome = Outcome::Certified;  // every box pruned against it
    } else {
      r_.outcome = Outcome::Certified;
    }
  }

  void split(const Box& box, const BoxEnclosure& enc, const Node& n, double upper) {
    int j = -1;
    auto splittable = [&](int k) {
      if (k < 0 || k >= static_cast<int>(box.size())) return false;
      const double w = box.width(k);
      if (!(w > kMinRelativeWidth * root_width_[k])) return false;
      const double m = box.centre()[k];
      return m > box.lo[k] && m < box.hi[k];
    };
    if (splittable(enc.split_first)) j = enc.split_first;
    if (j < 0 && enc.smear.size() == box.size()) {
      double best = 0.0;
      for (std::size_t k = 0; k < box.size(); ++k) {
        const double s = enc.smear[k];
        if (std::isfinite(s) && s > best && splittable(static_cast<int>(k))) {
          best = s;
          j = static_cast<int>(k);
        }
      }
    }
    if (j < 0) {  // no usable smear: the widest side relative to the root's
      double best = 0.0;
      for (std::size_t k = 0; k < box.size(); ++k) {
        if (!splittable(static_cast<int>(k))) continue;
        const double s = box.width(k) / root_width_[k];
        if (s > best) {
          best = s;
          j = static_cast<int>(k);
        }
      }
    }
    if (j < 0) {  // cannot be split further: an open leaf for good
      if (enc.ok) open_upper_ = std::max(open_upper_, upper);
      else ++r_.unevaluable_boxes;
      ++stuck_leaves_;
      if (TreeNode* t = tree_node(n.id)) t->bound = enc.ok ? upper : kInf;
      return;
    }
    // The problem's cut point when it lies well inside the side (a cut at a sliver's edge gains nothing).
    double at = box.centre()[j];
    if (j == enc.split_first && std::isfinite(enc.split_at)) {
      const double w = box.width(j), lo = box.lo[j] + 0.05 * w, hi = box.hi[j] - 0.05 * w;
      if (enc.split_at > lo && enc.split_at < hi) at = enc.split_at;
    }
    auto [l, r] = cut(box, static_cast<std::size_t>(j), at);
    if (tree_node(n.id)) {
      const int left = logged(next_id_, upper), right = logged(next_id_ + 1, upper);  // may move the nodes
      TreeNode* t = tree_node(n.id);
      t->kind = TreeNode::Kind::Split;
      t->variable = j;
      t->at = at;
      t->face = face_of(n.box, box);  // the halves are of the face the node was shrunk to
      t->left = left;
      t->right = right;
    }
    queue_.push(Node{std::move(l), upper, 0.5 * n.volume, next_id_++});
    queue_.push(Node{std::move(r), upper, 0.5 * n.volume, next_id_++});
  }

  // The log's node of engine node `id` (null without a log).
  TreeNode* tree_node(std::uint64_t id) {
    if (!log_ || id >= log_index_.size() || log_index_[id] < 0) return nullptr;
    return &log_->nodes[static_cast<std::size_t>(log_index_[id])];
  }
  // A new open node of the log for engine node `id` with the bound it inherits; its index (−1 without a log).
  int logged(std::uint64_t id, double bound) {
    if (!log_) return -1;
    if (log_index_.size() <= id) log_index_.resize(2 * id + 16, -1);
    log_index_[id] = static_cast<int>(log_->nodes.size());
    TreeNode t;
    t.bound = bound;
    log_->nodes.push_back(t);
    return log_index_[id];
  }
  // The variables monotonicity fixed: +j+1 at the upper end, −j−1 at the lower.
  static std::vector<int> face_of(const Box& node, const Box& enclosed) {
    std::vector<int> face;
    for (std::size_t j = 0; j < node.size(); ++j)
      if (node.width(j) > 0 && enclosed.width(j) <= 0)
        face.push_back(enclosed.lo[j] == node.hi[j] ? static_cast<int>(j) + 1 : -static_cast<int>(j) - 1);
    return face;
  }
  // Node `n` closed (bound) or outside D; the face it was shrunk to, if any.
  void log_closed(const Node& n, const Box& enclosed, TreeNode::Kind kind, double bound) {
    TreeNode* t = tree_node(n.id);
    if (!t) return;
    t->kind = kind;
    t->bound = bound;
    t->face = face_of(n.box, enclosed);
  }

  // A box around a counterexample whose enclosure is ≥ c everywhere: largest first.
  void seek_violation_box(const std::vector<double>& x) {
    const double c = *below_;
    for (int k = 1; k <= 40 && r_.boxes < b_.max_boxes + 64; ++k) {
      Box b = p_.box;
      for (std::size_t j = 0; j < b.size(); ++j) {
        const double h = 0.5 * std::ldexp(root_width_[j], -k);
        b.lo[j] = std::max(p_.box.lo[j], x[j] - h);
        b.hi[j] = std::min(p_.box.hi[j], x[j] + h);
      }
      const BoxEnclosure e = safe_enclose(p_, b);
      ++r_.boxes;
      if (e.ok && e.domain == Domain::Inside && e.value.lower() >= c) {
        r_.violation_box = b;
        r_.outcome = Outcome::ViolationBox;
        return;
      }
    }
  }

  void process(const Node& n, const JobOut& o) {
    processed_[n.id] = true;
    r_.boxes += o.evaluations;
    const PointValue& pv = o.centre_value;
    if (pv.ok && pv.in_domain && pv.value > r_.attained) {
      r_.attained = pv.value;
      r_.best_point = o.centre;
    }
    if (below_ && pv.ok && pv.in_domain && pv.value >= *below_) {
      r_.outcome = Outcome::Counterexample;
      r_.counterexample = o.centre;
      seek_violation_box(o.centre);
      stop_ = true;
      return;
    }
    BoxEnclosure e = o.enc;
    // A NaN or infinite bound closes nothing (and must not enter the work list's order).
    if (e.ok && !(std::isfinite(e.value.lower()) && std::isfinite(e.value.upper()))) e.ok = false;
    if (!e.ok) {
      split(o.box, e, n, kInf);
      return;
    }
    if (e.domain == Domain::Outside) {
      closed_volume_ += n.volume;
      log_closed(n, o.box, TreeNode::Kind::Outside, kInf);
      return;
    }
    const double up = e.value.upper();
    if (below_) {
      if (up < *below_) {
        closed_volume_ += n.volume;
        closed_upper_ = std::max(closed_upper_, up);
        log_closed(n, o.box, TreeNode::Kind::Closed, up);
        return;
      }
      if (e.domain == Domain::Inside && e.value.lower() >= *below_) {
        r_.outcome = Outcome::ViolationBox;
        r_.violation_box = o.box;
        r_.counterexample = o.centre;
        stop_ = true;
        return;
      }
    } else if (std::isfinite(reference()) && up <= reference() + tol_ * std::abs(reference())) {
      closed_volume_ += n.volume;
      closed_upper_ = std::max(closed_upper_, up);
      log_closed(n, o.box, TreeNode::Kind::Closed, up);
      return;
    }
    split(o.box, e, n, std::min(up, n.priority));
  }

  void finalise() {
    r_.upper = current_upper();
    r_.open_boxes = queue_.size() + stuck_leaves_;
    r_.proven_fraction = std::min(1.0, closed_volume_);
    if (r_.outcome == Outcome::Certified && !sup_mode()) r_.proven_fraction = 1.0;
    r_.seconds = elapsed();
    if (log_) {
      log_->outcome = to_string(r_.outcome);
      log_->upper = r_.upper;
      log_->attained = r_.attained;
      log_->best_point = r_.best_point;
      log_->counterexample = r_.counterexample;
      if (r_.violation_box) {
        log_->violation_lo = r_.violation_box->lo;
        log_->violation_hi = r_.violation_box->hi;
      }
      log_->boxes = r_.boxes;
      b_.recorder->add(b_.certificate, std::move(*log_));
    }
  }

  const Problem& p_;
  Budget b_;
  std::optional<double> below_;
  double tol_ = 0.0;
  double floor_ = -kInf;
  std::chrono::steady_clock::time_point start_;
  std::vector<double> root_width_;
  // A binary heap that can also report the largest bound among its nodes (in either order).
  class WorkList {
   public:
    explicit WorkList(Later order) : order_(order) {}
    bool empty() const { return heap_.empty(); }
    std::size_t size() const { return heap_.size(); }
    const Node& top() const { return heap_.front(); }
    void push(Node n) {
      heap_.push_back(std::move(n));
      std::push_heap(heap_.begin(), heap_.end(), order_);
    }
    void pop() {
      std::pop_heap(heap_.begin(), heap_.end(), order_);
      heap_.pop_back();
    }
    double max_priority() const {
      if (heap_.empty()) return -kInf;
      if (!order_.by_volume) return heap_.front().priority;
      double m = -kInf;
      for (const Node& n : heap_) m = std::max(m, n.priority);
      return m;
    }

   private:
    Later order_;
    std::vector<Node> heap_;
  };
  WorkList queue_;
  struct Flags {
    std::vector<char> v;
    std::vector<char>::reference operator[](std::uint64_t i) {
      if (i >= v.size()) v.resize(2 * i + 16, 0);
      return v[i];
    }
  } processed_;
  std::uint64_t next_id_ = 0;
  double closed_volume_ = 0.0;
  double closed_upper_ = -kInf;
  double open_upper_ = -kInf;
  std::size_t stuck_leaves_ = 0;
  bool stop_ = false;
  Result r_;
  std::unique_ptr<RunLog> log_;  // with Budget::recorder
  std::vector<int> log_index_;   // engine node id -> index in log_->nodes (−1: none)
};

Budget without_ledger(Budget b) {
  b.ledger = nullptr;
  return b;
}

// The fraction of `root`'s volume `piece` takes (zero-width sides excluded).
double volume_fraction(const Box& piece, const Box& root) {
  double f = 1.0;
  for (std::size_t j = 0; j < root.size(); ++j)
    if (root.width(j) > 0) f *= piece.width(j) / root.width(j);
  return f;
}

// The pieces' results as one run's (Budget::pieces). `below`: the threshold, or a sup with `tolerance`
// and `floor`.
Result combined(const std::vector<Box>& pieces, const Box& root, const std::vector<Result>& parts,
                std::optional<double> below, double tolerance, double floor) {
  Result r;
  r.upper = -kInf;
  bool all_certified = true, unevaluable = false;
  const Result* failing = nullptr;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Result& p = parts[i];
    r.upper = std::isnan(p.upper) || std::isnan(r.upper) ? kNaN : std::max(r.upper, p.upper);  // NaN: no bound
    if (p.attained > r.attained) {
      r.attained = p.attained;
      r.best_point = p.best_point;
    }
    r.proven_fraction += volume_fraction(pieces[i], root) * p.proven_fraction;
    r.boxes += p.boxes;
    r.open_boxes += p.open_boxes;
    r.unevaluable_boxes += p.unevaluable_boxes;
    r.time_capped = r.time_capped || p.time_capped;
    r.budget_exhausted = r.budget_exhausted || p.budget_exhausted;
    r.seconds += p.seconds;
    all_certified = all_certified && p.outcome == Outcome::Certified;
    unevaluable = unevaluable || p.unevaluable_boxes > 0;
    if (!failing && (p.outcome == Outcome::Counterexample || p.outcome == Outcome::ViolationBox)) failing = &p;
  }
  if (below) {
    if (failing) {
      r.outcome = failing->outcome;
      r.counterexample = failing->counterexample;
      r.violation_box = failing->violation_box;
    } else if (all_certified) {
      r.outcome = Outcome::Certified;
      r.proven_fraction = 1.0;
    }
    return r;
  }
  // A sup: each piece's bound against the best value attained by any (a piece far below it need not have
  // closed its own bracket). A time cap or an unevaluable box leaves it open, as in one run.
  const double reference = std::max(r.attained, floor);
  const bool closed = !unevaluable && !r.time_capped && std::isfinite(reference) && std::isfinite(r.upper) &&
                      r.upper - reference <= tolerance * std::abs(reference);
  if (closed) {
    r.outcome = Outcome::Certified;
    r.budget_exhausted = false;
  }
  return r;
}

// `run` on each piece of p, each with the whole budget (through the ledger when set); pending while any
// piece is.
template <class Run>
Result in_pieces(const Problem& p, const Budget& b, std::optional<double> below, double tolerance, double floor,
                 const Run& run) {
  const std::vector<Box> pieces = pieces_of(p.box, b.pieces);
  Budget one = b;
  one.pieces = 1;
  std::vector<Result> parts;
  bool pending = false;
  for (const Box& box : pieces) {
    Problem q = p;
    q.box = box;
    parts.push_back(run(q, one));
    pending = pending || parts.back().pending;
  }
  if (pending) return pending_result();
  return combined(pieces, p.box, parts, below, tolerance, floor);
}

}  // namespace

std::vector<Box> pieces_of(const Box& box, std::size_t n) {
  std::deque<Box> open{box};  // breadth-first: halves queue behind the pieces of the depth before
  std::vector<Box> whole;     // pieces no side of which can be cut
  while (!open.empty() && open.size() + whole.size() < n) {
    Box b = std::move(open.front());
    open.pop_front();
    int j = -1;
    double widest = 0.0;
    const std::vector<double> m = b.centre();
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double w = box.width(k) > 0 ? b.width(k) / box.width(k) : 0.0;
      if (w > widest && m[k] > b.lo[k] && m[k] < b.hi[k]) {
        widest = w;
        j = static_cast<int>(k);
      }
    }
    if (j < 0) {
      whole.push_back(std::move(b));
      continue;
    }
    auto [l, r] = bisect(b, static_cast<std::size_t>(j));
    open.push_back(std::move(l));
    open.push_back(std::move(r));
  }
  whole.insert(whole.end(), open.begin(), open.end());
  return whole;
}

Result prove_below(const Problem& p, double c, const Budget& b) {
  if (b.pieces > 1)
    return in_pieces(p, b, c, 0.0, -kInf, [&](const Problem& q, const Budget& one) { return prove_below(q, c, one); });
  if (b.ledger) return shared_run(p, {"below", c, -kInf}, b, [&] { return prove_below(p, c, without_ledger(b)); });
  return Engine(p, b, c, 0.0, -kInf).run();
}
Result bracket_sup(const Problem& p, double tolerance, const Budget& b, double floor) {
  if (b.pieces > 1)
    return in_pieces(p, b, std::nullopt, tolerance, floor,
                     [&](const Problem& q, const Budget& one) { return bracket_sup(q, tolerance, one, floor); });
  if (b.ledger)
    return shared_run(p, {"sup", tolerance, floor}, b,
                      [&] { return bracket_sup(p, tolerance, without_ledger(b), floor); });
  return Engine(p, b, std::nullopt, tolerance, floor).run();
}

}  // namespace afsmc::certify
