// Problems on the plant's mass matrix and its rate: every entry enclosed (natural ∩ centred form), then
// the sound norm and eigenvalue bounds of certify/norms.hpp on the interval matrix.
#include <Eigen/Eigenvalues>
#include <memory>

#include "certify/norms.hpp"
#include "certify/problem_inputs.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"
#include "proofs/objectives.hpp"

namespace afsmc::certify {

namespace {

enum class MatrixMeasure { NegLambdaMin, Norm };

template <class MatrixOf>
Problem matrix_problem(const proofs::ProofSystem& sys, std::string name, std::string kind, MatrixMeasure measure,
                       MatrixOf matrix_of) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  Problem p;
  p.name = std::move(name);
  p.definition = {std::move(kind), {}};
  p.box = region_box(sys.region);
  p.inputs = problem_inputs(sys, {static_cast<double>(measure)});
  p.enclose = [sp, measure, matrix_of](const Box& box) {
    BoxEnclosure out;
    const Enclosures<9> e = enclose_outputs<9>(box, [&](const auto& x, auto& o) {
      using T = typename std::decay_t<decltype(x)>::value_type;
      Mat3<T> m;
      if (!matrix_of(*sp, proofs::unpack_point(x), m)) return false;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) o[3 * i + j] = m(i, j);
      return true;
    });
    if (!e.ok) return out;
    Mat3<Interval> a;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a(i, j) = e.value[3 * i + j];
    double lo = 0.0, hi = 0.0;
    if (measure == MatrixMeasure::Norm) {
      hi = spectral_norm_upper(a);
      lo = 0.0;
    } else {
      hi = -lambda_min_lower(a);
      lo = -lambda_min_upper(a);
    }
    if (!std::isfinite(hi) || !std::isfinite(lo) || lo > hi) return out;
    out.ok = true;
    out.domain = Domain::Inside;
    out.value = Interval(lo, hi);
    // Split where the entries vary most; no gradient of the norm itself (no monotonicity).
    out.smear.assign(kVars, 0.0);
    for (int k = 0; k < 9; ++k) {
      const std::vector<double> s = smear_of(box, e.gradient[k]);
      for (int j = 0; j < kVars; ++j) out.smear[j] = std::max(out.smear[j], s[j]);
    }
    return out;
  };
  p.point = [sp, measure, matrix_of](const std::vector<double>& x) {
    PointValue v;
    Mat3<double> m;
    if (!matrix_of(*sp, proofs::unpack_point(x), m) || !m.allFinite()) return v;
    if (measure == MatrixMeasure::Norm) {
      v.value = spectral_norm(m);
    } else {
      Eigen::SelfAdjointEigenSolver<Mat3<double>> es(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly);
      v.value = -es.eigenvalues()(0);
    }
    v.ok = std::isfinite(v.value);
    v.in_domain = true;
    return v;
  };
  return p;
}

}  // namespace

Problem mass_lambda_min_problem(const proofs::ProofSystem& sys) {
  return matrix_problem(sys, "-lambda_min((M + M^T)/2)", "matrix.neg_lambda_min.M", MatrixMeasure::NegLambdaMin,
                        proofs::PlantMass{});
}
Problem mass_norm_problem(const proofs::ProofSystem& sys) {
  return matrix_problem(sys, "||M||_2", "matrix.norm.M", MatrixMeasure::Norm, proofs::PlantMass{});
}
Problem mass_rate_norm_problem(const proofs::ProofSystem& sys) {
  return matrix_problem(sys, "||Mdot||_2", "matrix.norm.Mdot", MatrixMeasure::Norm, proofs::PlantMassRate{});
}

}  // namespace afsmc::certify
