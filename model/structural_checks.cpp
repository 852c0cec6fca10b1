#include "model/structural_checks.hpp"

#include <iomanip>

namespace afsmc::model {

std::string StateBox::describe() const {
  std::ostringstream os;
  os << std::setprecision(6) << "q in [" << q_lo[0] << "," << q_hi[0] << "]x[" << q_lo[1] << "," << q_hi[1] << "]x["
     << q_lo[2] << "," << q_hi[2] << "], |qd| <= [" << qd_max[0] << "," << qd_max[1] << "," << qd_max[2]
     << "], |qdd| <= [" << qdd_max[0] << "," << qdd_max[1] << "," << qdd_max[2] << "], |tau| <= [" << tau_max[0] << ","
     << tau_max[1] << "," << tau_max[2] << "]";
  return os.str();
}

SampleSet sample_box(const StateBox& box, const SampleSpec& spec) {
  std::vector<BoxSample> out;
  out.reserve(64 + spec.samples);
  Rng rng(spec.seed);
  auto fill_rest = [&](BoxSample& s) {
    for (int i = 0; i < 3; ++i) {
      s.qdd[i] = rng.uniform(-box.qdd_max[i], box.qdd_max[i]);
      s.tau[i] = rng.uniform(-box.tau_max[i], box.tau_max[i]);
    }
  };
  {
    for (int c = 0; c < 64; ++c) {
      BoxSample s;
      for (int i = 0; i < 3; ++i) {
        s.q[i] = (c >> i) & 1 ? box.q_hi[i] : box.q_lo[i];
        s.qd[i] = (c >> (3 + i)) & 1 ? box.qd_max[i] : -box.qd_max[i];
      }
      fill_rest(s);
      out.push_back(s);
    }
  }
  for (std::size_t n = 0; n < spec.samples; ++n) {
    BoxSample s;
    for (int i = 0; i < 3; ++i) {
      s.q[i] = rng.uniform(box.q_lo[i], box.q_hi[i]);
      s.qd[i] = rng.uniform(-box.qd_max[i], box.qd_max[i]);
    }
    fill_rest(s);
    out.push_back(s);
  }
  return SampleSet{std::move(out), box.describe(), spec.seed};
}

SampleSet single_point(const Vec3<double>& q, const Vec3<double>& qd, const Vec3<double>& G) {
  const Vec3<double> ones = Vec3<double>::Ones();
  std::ostringstream os;
  os << std::setprecision(17) << "the single state q = [" << q[0] << ", " << q[1] << ", " << q[2] << "], qd = ["
     << qd[0] << ", " << qd[1] << ", " << qd[2] << "] (qdd = [1,1,1], tau = G + [1,1,1])";
  return SampleSet{{BoxSample{q, qd, ones, G + ones}}, os.str(), std::nullopt};
}

std::vector<Evidence> run_structural_checks(const Model<double>& model, const StateBox& box, const SampleSpec& spec) {
  return run_structural_checks(model, sample_box(box, spec));
}

std::vector<Evidence> pointwise_checks(const Model<double>& model, const Vec3<double>& q, const Vec3<double>& qd) {
  return run_structural_checks(model, single_point(q, qd, model.G(q)));
}

}  // namespace afsmc::model
