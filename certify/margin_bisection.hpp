#pragma once
// A margin as a bracket of evaluated values: the largest value of a scale at which a certified chain
// still closes (a disturbance scale, a parameter deviation), or the least at which it closes (a gain scale).
// Each end is a value that was evaluated: `certified` closed there, `open` did not (not closed: refuted, or the
// budget ran out — `closes` says only whether it closed). Between the ends nothing is claimed; bisection
// assumes the chain closes on one side of a threshold, and where it does not the bracket is still what was
// evaluated, never interpolated.
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace afsmc::certify {

struct MarginStep {
  double value = 0.0;
  bool closed = false;
};

struct MarginBracket {
  // The chain closes for small values (d scale, deviation) or for large ones (K scale).
  bool closes_below = true;
  double certified = std::numeric_limits<double>::quiet_NaN();  // NaN: no evaluated value closed
  double open = std::numeric_limits<double>::quiet_NaN();       // NaN: every evaluated value closed
  std::vector<MarginStep> steps;                                // in evaluation order
};

// Starts at `start` (in [lo, hi]); moves by factors of 2 (from 0: to `first_step`) towards the side it has
// not found yet, at most `expansions` times, within [lo, hi]; then `bisections` midpoints between the ends.
inline MarginBracket bracket_margin(double start, double lo, double hi, bool closes_below, int expansions,
                                    int bisections, double first_step, const std::function<bool(double)>& closes) {
  MarginBracket b;
  b.closes_below = closes_below;
  auto eval = [&](double v) {
    const bool c = closes(v);
    b.steps.push_back({v, c});
    if (c) {
      // The best certified value: the largest where the chain closes below, the least where above.
      if (std::isnan(b.certified) || (closes_below ? v > b.certified : v < b.certified)) b.certified = v;
    } else if (std::isnan(b.open) || (closes_below ? v < b.open : v > b.open)) {
      b.open = v;
    }
    return c;
  };
  auto away = [&](double v, bool up) {  // the next value outwards, within [lo, hi]
    if (up) return std::min(hi, v > 0 ? 2.0 * v : first_step);
    return std::max(lo, v / 2.0);
  };
  double v = start;
  const bool c0 = eval(v);
  // Closed at start: look for an open end on the side of larger (closes_below) or smaller values; not closed:
  // for a certified end on the other side.
  const bool up = c0 == closes_below;
  for (int k = 0; k < expansions; ++k) {
    const double next = away(v, up);
    if (next == v) break;  // at the limit
    v = next;
    if (eval(v) != c0) break;
  }
  for (int k = 0; k < bisections; ++k) {
    if (std::isnan(b.certified) || std::isnan(b.open)) break;
    const double mid = 0.5 * (b.certified + b.open);
    if (mid == b.certified || mid == b.open) break;
    eval(mid);
  }
  return b;
}

}  // namespace afsmc::certify
