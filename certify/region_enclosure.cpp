#include "certify/region_enclosure.hpp"

#include <cmath>

#include "certify/norms.hpp"

namespace afsmc::proofs {
template ClosedLoopPoint<certify::Grad> closed_loop(const ProofSystem&, const RegionPoint<certify::Grad>&);
}  // namespace afsmc::proofs

namespace afsmc::certify {

Box region_box(const proofs::Region& r) {
  Box b;
  proofs::region_bounds(r, b.lo, b.hi);
  return b;
}

SlidingDomain sliding_domain(const proofs::ProofSystem& sys) {
  SlidingDomain d;
  const auto& sw = sys.controller.switching;
  const bool layer = sw.kind != control::Switching::Sign && sys.region.outside_boundary_layer;
  for (int i = 0; i < 3; ++i) d.t[i] = layer ? sw.phi[i] : sys.config.orthant_margin;
  for (int i = 0; i < 3; ++i) d.weight[i] = sw.kind == control::Switching::Sign ? sw.K[i] : sw.K[i] / sw.phi[i];
  return d;
}

bool in_domain(const SlidingDomain& d, const Vec3<double>& s) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(s[i]) >= d.t[i]) return true;
  return false;
}

Domain classify(const SlidingDomain& d, const std::array<Interval, 3>& s) {
  bool outside = true;
  for (int i = 0; i < 3; ++i) {
    if (s[i].lower() >= d.t[i] || s[i].upper() <= -d.t[i]) return Domain::Inside;
    if (!(s[i].lower() > -d.t[i] && s[i].upper() < d.t[i])) outside = false;
  }
  return outside ? Domain::Outside : Domain::Partial;
}

SlidingSplit sliding_split(const SlidingDomain& d, const Box& box, const std::array<Interval, 3>& s,
                           const std::array<Interval, 3>& s_centre,
                           const std::array<std::array<Interval, kVars>, 3>& ds) {
  SlidingSplit out;
  int joint = -1;
  double widest = 0.0, edge_of_joint = 0.0;
  for (int i = 0; i < 3; ++i) {
    auto straddles = [&](double edge) { return s[i].lower() < edge && s[i].upper() > edge; };
    // 0 is an edge for every switching kind: the sign of s_i decides which branch of the law's terms holds.
    const double mid = boost::numeric::median(s_centre[i]);
    bool edge = false;
    double nearest = 0.0;
    for (double e : {0.0, d.t[i], -d.t[i]}) {
      if (!straddles(e)) continue;
      if (!edge || std::abs(e - mid) < std::abs(nearest - mid)) nearest = e;
      edge = true;
    }
    const double w = d.weight[i] * (s[i].upper() - s[i].lower());
    if (edge && w > widest) {
      widest = w;
      joint = i;
      edge_of_joint = nearest;
    }
  }
  if (joint < 0) return out;
  double score = 0.0;
  for (int j = 0; j < kVars; ++j) {
    const double v = magnitude(ds[joint][j]) * box.width(j);
    if (std::isfinite(v) && v > score) {
      score = v;
      out.variable = j;
    }
  }
  if (out.variable < 0) return out;
  const double slope = boost::numeric::median(ds[joint][out.variable]);
  const double mid = boost::numeric::median(s_centre[joint]);
  if (std::isfinite(slope) && slope != 0.0 && std::isfinite(mid))
    out.at = box.centre()[out.variable] + (edge_of_joint - mid) / slope;
  return out;
}

std::vector<double> smear_of(const Box& box, const std::array<Interval, kVars>& g) {
  std::vector<double> s(kVars);
  for (int j = 0; j < kVars; ++j) s[j] = box.width(j) > 0 ? magnitude(g[j]) * box.width(j) : 0.0;
  return s;
}

}  // namespace afsmc::certify
