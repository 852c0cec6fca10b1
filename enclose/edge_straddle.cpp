#include "enclose/edge_straddle.hpp"

#include <algorithm>

#include "common/text_format.hpp"

namespace afsmc::enclose {
namespace {

std::vector<double> edges_of(const control::SwitchingConfig& c, int i) {
  switch (c.kind) {
    case control::Switching::Sat: return {-c.phi[i], c.phi[i]};
    case control::Switching::Sign: return {0.0};
    case control::Switching::Tanh: return {};
  }
  return {};
}

bool straddles(const Interval& s, double edge) { return s.lower() < edge && edge < s.upper(); }

// Three significant digits: a note's figures are for reading (the evidence's figures keep every digit).
std::string short_number(double x) { return fmt_num(x, 3); }

}  // namespace

std::vector<EdgeStraddle> edge_straddles(const EnclosureResult& run, const control::ControllerConfig& c) {
  std::vector<EdgeStraddle> out;
  if (run.samples.empty() || c.kind == control::ControllerKind::Ctc) return out;
  const std::size_t last = run.samples.size() - 1;
  for (int i = 0; i < 3; ++i) {
    EdgeStraddle x{i, {}, last};
    for (const double edge : edges_of(c.switching, i)) {
      if (!straddles(run.samples[last].s[i], edge)) continue;
      std::size_t since = last;
      while (since > 0 && straddles(run.samples[since - 1].s[i], edge)) --since;
      x.edges.push_back(edge);
      x.since = std::min(x.since, since);
    }
    if (!x.edges.empty()) out.push_back(x);
  }
  return out;
}

std::string straddle_note(const EdgeStraddle& x, const EnclosureResult& run, const control::ControllerConfig& c) {
  const std::string j = std::to_string(x.joint + 1);
  const SampleEnclosure& last = run.samples.back();
  const Interval& s = last.s[x.joint];
  std::string edges;
  for (const double e : x.edges) edges += (edges.empty() ? "" : " and ") + short_number(e);
  std::string note = "at the last enclosed sample (t = " + short_number(last.t) + " s) s" + j + " ≈ [" +
                     short_number(s.lower()) + ", " + short_number(s.upper()) + "] straddles joint " + j +
                     "'s switching edge" + (x.edges.size() > 1 ? "s" : "") + " s" + j + " = " + edges +
                     ", without a break since sample " + std::to_string(x.since) +
                     " (t = " + short_number(run.samples[x.since].t) + " s)";
  if (c.switching.kind == control::Switching::Sat) {
    const double layer = 2 * c.switching.phi[x.joint];
    note += ", " + short_number(boost::numeric::width(s) / layer) + " times the layer's width 2φ" + j + " = " +
            short_number(layer);
  }
  note += "; τ" + j + "'s enclosure ";
  if (x.since > 0)
    note += short_number(boost::numeric::width(run.samples[x.since - 1].tau[x.joint])) + " wide the sample before, ";
  note += short_number(boost::numeric::width(last.tau[x.joint])) +
          " at the last (the switching term alone differs by " + "up to 2K" + j + " = " +
          short_number(2 * c.switching.K[x.joint]) + " across an edge)";
  return note;
}

}  // namespace afsmc::enclose
