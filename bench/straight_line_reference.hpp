#pragma once
// A straight-line reference of the default study's `constant` run (AFSMC, Gaussian fuzzy λ of eq. 4, the
// derived law with sat switching, the lagrangian plant, sampled-data RK4 at one step per 1 ms sample): the
// tool's arithmetic in the tool's order on plain doubles, without its checks, callbacks or output series, so
// that bench_simulation can state what the tool's structure costs. Only for that one loop: the zeros of the
// lagrangian model's M and C are not stored, the reference is constant, there is no disturbance or torque
// limit (bench_simulation checks the study is of this shape before using it).

namespace afsmc::bench {

// One model's numbers (lagrangian variant): the plant's, or the controller's nominal one.
struct StraightLineModel {
  double m2 = 0.0, m3 = 0.0, g = 0.0, Iz = 0.0, c3 = 0.0;
  double viscous[3] = {0.0, 0.0, 0.0}, coulomb[3] = {0.0, 0.0, 0.0};
  double coulomb_smoothing = 1.0;
};

struct StraightLineParams {
  StraightLineModel plant, nominal;
  double e_universe[3] = {1.0, 1.0, 1.0}, ed_universe[3] = {1.0, 1.0, 1.0};
  double sigma = 1.0;             // Gaussian width on the normalised axis
  double rule_output[5][5] = {};  // output[rules[a][b]]: row a = e set, column b = ė set
  double K[3] = {}, phi[3] = {};  // switching gains and boundary layers
  double target[3] = {};          // constant q_d
  double q0[3] = {}, qd0[3] = {};
  double sample_time = 1e-3, duration = 5.0;
};

struct StraightLineState {
  double q[3] = {}, qd[3] = {};
};

// The run's final state. cancel_common_factor: the memberships without the factor exp(−x²/(2σ²)) that every
// weight of eq. (4)'s numerator and denominator shares (one exp per input instead of five); the same λ in
// exact arithmetic, not bit for bit.
// trace: when given, [q, q̇] at each of the straight_line_intervals(p) + 1 sample times (6 doubles each).
StraightLineState run_straight_line(const StraightLineParams& p, bool cancel_common_factor, double* trace = nullptr);
// The sample intervals of the run: the tool's count, ⌈duration / Ts − 1e-9⌉.
long straight_line_intervals(const StraightLineParams& p);

// exp calls per controller sample: 30 (3 joints × 2 inputs × 5 sets), or 6 with the factor cancelled.
int straight_line_exp_per_sample(bool cancel_common_factor);

}  // namespace afsmc::bench
