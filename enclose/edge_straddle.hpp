#pragma once
// Why an enclosure stopped, as facts of its last samples: the switching term K_i sw(s_i) of eq. (3) has edges
// (sat: s_i = ±φ_i, where it stops being linear; sign: s_i = 0, where it jumps), and a set whose s_i straddles
// one holds runs on both sides, whose switching torques differ by up to 2K_i. One convex set then covers both
// motions, and its τ_i can widen to an input larger than the gain meant to dominate the disturbance
// (enclose/README.md, "Where it stops"). These are the facts behind a blow-up, not a proof of its cause;
// smooth switching (tanh) and the computed-torque law have no edge.
#include <cstddef>
#include <string>
#include <vector>

#include "control/controller_config.hpp"
#include "enclose/sampled_enclosure.hpp"

namespace afsmc::enclose {

// A joint whose s_i's enclosure straddles (lower < edge < upper) one or more edges at the last enclosed sample.
struct EdgeStraddle {
  int joint = 0;
  std::vector<double> edges;  // the values of s_i at the straddled edges, lowest first: ±φ_i, or 0 (sign)
  std::size_t since = 0;      // the first sample of the unbroken straddle (of any of them) up to the last
};

// Joint by joint; empty for a run with no samples and for switching without an edge.
std::vector<EdgeStraddle> edge_straddles(const EnclosureResult& run, const control::ControllerConfig& c);

// One sentence: the joint's s_i, the edges, since when, s_i's width against the layer's 2φ_i (sat), and τ_i's
// width the sample before the straddle and at the last sample.
std::string straddle_note(const EdgeStraddle& x, const EnclosureResult& run, const control::ControllerConfig& c);

}  // namespace afsmc::enclose
