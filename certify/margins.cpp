#include "certify/margins.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "certify/composition.hpp"
#include "certify/evidence_names.hpp"
#include "certify/margin_bisection.hpp"
#include "common/errors.hpp"
#include "common/special_values.hpp"

namespace afsmc::certify {

namespace {

bool margin_certified(const Evidence& e) { return e.verdict == Verdict::Pass && e.strength == Strength::Certified; }

const Evidence* find_evidence(const std::vector<Evidence>& ev, const std::string& id) {
  for (const Evidence& e : ev)
    if (e.id == id) return &e;
  return nullptr;
}

// One evaluation of the chain: whether each of margin_chain_ids() is certified (absent: not evaluated).
struct ChainOutcome {
  std::map<std::string, bool> certified;
  bool closed() const {
    for (const std::string& id : margin_chain_ids()) {
      const auto it = certified.find(id);
      if (it == certified.end() || !it->second) return false;
    }
    return true;
  }
};

// The decrease by composition only (a 22-variable branch-and-bound to the budget would decide nothing the
// margin needs, slowly); R.* only once it holds.
//
// The constants of (9), (10) close their brackets to twice the study's tolerances: an evaluation has no Ipopt
// search for their lower ends (prove has), and the conditions need only the proven upper ends, which any width
// leaves sound. R.* run on the study's own configuration.
ChainOutcome evaluate_chain(const proofs::ProofSystem& sys, const CertifyConfig& study_config,
                            const TrajectoryOptions& trajectory) {
  CertifyConfig config = study_config;
  config.constant_tolerance *= 2.0;
  config.beta2_tolerance *= 2.0;
  ChainOutcome out;
  const bool robust = region_has_force(sys);
  const std::string bound_id = robust ? "C.O9.bound.robust" : "C.O9.bound";
  const std::string adequacy_id = robust ? "C.O10.adequacy.robust" : "C.O10.adequacy";
  const std::vector<Evidence> c = certify_obligations(sys, config, SearchedConstants{}, {}, {bound_id, adequacy_id});
  const Evidence* bound = find_evidence(c, bound_id);
  const Evidence* adequacy = find_evidence(c, adequacy_id);
  const bool decrease = bound && adequacy && margin_certified(*bound) && margin_certified(*adequacy) &&
                        composed_decrease_upper(bound->worst, adequacy->worst) < 0;
  out.certified["C.O10.decrease"] = decrease;
  if (!decrease) return out;
  for (const Evidence& e : certify_trajectory_sets(sys, study_config, {}, trajectory).evidence)
    out.certified[e.id] = margin_certified(e);
  return out;
}

struct MarginSpec {
  std::string id, claim, scope;
  double reference, start, lo, hi, first_step;
  bool closes_below;
  std::function<proofs::ProofSystem(double)> at;
};

std::string margin_num(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

Evidence margin_evidence(const CertifyConfig& config, const TrajectoryOptions& trajectory, const MarginOptions& options,
                         const MarginSpec& m, const Progress& progress) {
  std::vector<std::pair<double, ChainOutcome>> runs;
  auto closes = [&](double v) {
    if (progress) progress("margins: " + m.id + " at " + margin_num(v));
    ChainOutcome o = evaluate_chain(m.at(v), config, trajectory);
    const bool c = o.closed();
    runs.emplace_back(v, std::move(o));
    return c;
  };
  const MarginBracket b =
      bracket_margin(m.start, m.lo, m.hi, m.closes_below, options.expansions, options.bisections, m.first_step, closes);
  Evidence e = make_evidence(m.id, "eqs. (9'), (10'); R.*", {}, m.claim);
  e.region = m.scope + "; " + proofs::describe_region(m.at(m.reference).region);  // at the study's value
  e.samples = runs.size();
  e.tolerance = kNaN;
  e.figures["certified"] = b.certified;
  e.figures["open"] = b.open;
  e.figures["reference"] = m.reference;
  e.figures["evaluations"] = static_cast<double>(runs.size());
  e.worst = b.certified;
  e.worst_label = m.closes_below ? "largest value where the chain is certified" : "least value where it is certified";
  std::ostringstream steps;
  steps << "evaluated (value: closed?):";
  for (const MarginStep& s : b.steps)
    steps << " " << margin_num(s.value) << (s.closed ? ": closed" : ": not closed") << ";";
  e.notes.push_back(steps.str());
  std::ostringstream br;
  br << "bracket: " << (m.closes_below ? "[largest certified " : "[smallest not closed ")
     << margin_num(m.closes_below ? b.certified : b.open) << ", "
     << (m.closes_below ? "smallest not closed " : "least certified ")
     << margin_num(m.closes_below ? b.open : b.certified)
     << "] (NaN: none evaluated; not closed = refuted or beyond the budget, not told apart)";
  e.notes.push_back(br.str());
  // Per certificate, from the same evaluations (not bisected for it).
  for (const std::string& id : margin_chain_ids()) {
    double cert = kNaN, open = kNaN;
    for (const auto& [v, o] : runs) {
      const auto it = o.certified.find(id);
      if (it == o.certified.end()) continue;
      double& end = it->second ? cert : open;
      const bool better = it->second == m.closes_below ? v > end : v < end;
      if (std::isnan(end) || better) end = v;
    }
    e.figures["certified." + id] = cert;
    e.figures["open." + id] = open;
  }
  const bool holds =
      !std::isnan(b.certified) && (m.closes_below ? b.certified >= m.reference : b.certified <= m.reference);
  if (holds) {
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
    e.notes.push_back("the study's value " + margin_num(m.reference) + " is on the certified side of the bracket");
  } else {
    e.verdict = Verdict::Inconclusive;
    e.strength = Strength::Searched;
    e.notes.push_back("the chain is not certified at the study's value " + margin_num(m.reference) +
                      " (the bracket says where it is)");
  }
  return e;
}

}  // namespace

const std::vector<std::string>& margin_ids() {
  static const std::vector<std::string> ids{"M.disturbance_scale", "M.deviation", "M.gain_scale"};
  return ids;
}

const std::vector<std::string>& margin_chain_ids() {
  static const std::vector<std::string> ids{"C.O10.decrease", "R.reaching", "R.invariant", "R.settling", "R.sampled"};
  return ids;
}

std::vector<Evidence> certified_margins(const proofs::ProofSystem& sys, const CertifyConfig& config,
                                        const TrajectoryOptions& trajectory, const MarginOptions& options,
                                        const Progress& progress) {
  validate(config);
  for (const std::string& id : options.only)
    if (std::find(margin_ids().begin(), margin_ids().end(), id) == margin_ids().end())
      throw InputError("margin id", "unknown \"" + id + "\" (one of M.disturbance_scale, M.deviation, M.gain_scale)");
  if (!(options.expansions >= 0 && options.expansions <= 10))
    throw InputError("expansions", "must be an integer in [0, 10]");
  if (!(options.bisections >= 0 && options.bisections <= 20))
    throw InputError("bisections", "must be an integer in [0, 20]");
  if (!(options.disturbance_bound.allFinite() && options.disturbance_bound.minCoeff() >= 0))
    throw InputError("disturbance bound", "must be finite and >= 0");
  if (!(std::isfinite(options.gain_deviation) && options.gain_deviation >= 0 && options.gain_deviation < 1))
    throw InputError("gain deviation", "must be in [0, 1)");
  const Vec3<double> d = options.disturbance_bound;
  const double delta = sys.region.parameter_deviation;
  std::vector<MarginSpec> specs;
  specs.push_back({"M.disturbance_scale",
                   "the chain (C.O10.decrease by composition, R.reaching, R.invariant, R.settling, R.sampled) is "
                   "certified for |f_ext| <= alpha x " +
                       vec_text(d) + " (the scenarios' bound), up to alpha",
                   "at the study's K and plant deviation " + margin_num(delta), 1.0, 1.0, 0.0, 16.0, 0.25, true,
                   [sys, d](double a) {
                     proofs::ProofSystem s = sys;
                     s.region.fext_max = a * d;
                     return s;
                   }});
  specs.push_back({"M.deviation",
                   "the chain is certified for plant parameters m1, m2, m3, Iz within x(1 +- delta), up to delta",
                   "at the study's K and |f_ext| <= " + vec_text(sys.region.fext_max), delta, delta, 0.0, 0.8, 0.05,
                   true, [sys](double v) {
                     proofs::ProofSystem s = sys;
                     s.region.parameter_deviation = v;
                     return s;
                   }});
  const double gain_delta = std::max(delta, options.gain_deviation);
  specs.push_back(
      {"M.gain_scale",
       "the chain is certified with K = kappa x the study's K " + vec_text(sys.controller.switching.K) +
           ", from kappa on",
       "at |f_ext| <= " + vec_text(d) + " (the scenarios' bound) and plant deviation " + margin_num(gain_delta), 1.0,
       1.0, 1.0 / 64, 64.0, 1.0, false, [sys, d, gain_delta](double k) {
         proofs::ProofSystem s = sys;
         s.region.fext_max = d;
         s.region.parameter_deviation = gain_delta;
         s.controller.switching.K = k * sys.controller.switching.K;
         return s;
       }});
  std::vector<Evidence> out;
  for (const MarginSpec& m : specs)
    if (options.only.empty() || std::find(options.only.begin(), options.only.end(), m.id) != options.only.end())
      out.push_back(margin_evidence(config, trajectory, options, m, progress));
  return out;
}

}  // namespace afsmc::certify
