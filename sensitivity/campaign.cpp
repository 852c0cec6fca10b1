#include "sensitivity/campaign.hpp"

#include <algorithm>
#include <chrono>
#include <ostream>

#include "campaign/evidence_from_json.hpp"
#include "campaign/groups.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/process_pool.hpp"
#include "common/text_format.hpp"
#include "sensitivity/harmless.hpp"
#include "study/validate.hpp"

namespace afsmc::sensitivity {
namespace {

int index_of(Stage s) { return static_cast<int>(std::find(kStages.begin(), kStages.end(), s) - kStages.begin()); }

// How the deciding stage's evidence was obtained.
Strength strength_of(Stage s) {
  switch (s) {
    case Stage::Model:
    case Stage::Properties: return Strength::Sampled;
    case Stage::Obligations: return Strength::Searched;
    default: return Strength::Simulated;
  }
}

std::string stages_text(Stage last) {
  std::string out = "stages ";
  for (const Stage s : kStages) {
    out.append(to_string(s));
    if (s == last) break;
    out.append(", ");
  }
  return out;
}

}  // namespace

Evidence fault_evidence(const Fault& f, const StagedOutcome& g, Stage last, std::uint64_t seed) {
  const bool breaking = f.expected_stage.has_value();
  const std::string claim =
      f.control()  ? "the gate without a baseline accepts the unmodified study"
      : f.harmless ? "the gate without a baseline accepts a harmless change (a false alarm if not)"
      : breaking   ? "the gate without a baseline rejects the fault (it breaks " + f.breaks + ") by stage " +
                       to_string(*f.expected_stage)
                 : "documented limit: the gate without a baseline is not required to reject the fault";
  Evidence e = make_evidence("sensitivity." + f.id, "afsmc gate --quick, no baseline", {}, claim);
  e.region = "the fault's study, quick mode, " + stages_text(last) + " (stopped at the first case not passing)";
  e.seed = seed;
  e.samples = static_cast<std::size_t>(g.cases);
  e.worst_label = "rejected (1) or accepted (0)";
  e.worst = g.rejected() ? 1.0 : 0.0;
  e.strength = strength_of(g.rejected() ? *g.rejected_at : g.last_run);
  e.figures["rejected"] = e.worst;
  e.figures["rejected_by_fail"] = g.rejected() && g.rejected_by->verdict == Verdict::Fail ? 1.0 : 0.0;
  e.figures["stages_run"] = index_of(g.last_run) + 1;
  e.figures["breaking"] = breaking ? 1.0 : 0.0;
  e.figures["control"] = f.control() ? 1.0 : 0.0;
  e.figures["harmless"] = f.harmless ? 1.0 : 0.0;
  e.notes.push_back("change: " + f.change);
  if (g.rejected())
    e.notes.push_back("rejected by: " + g.rejected_by->suite + " / " + g.rejected_by->name + " (" +
                      to_string(g.rejected_by->verdict) + "): " + g.rejected_by->figure);
  else e.notes.push_back("rejected by: none: every case of " + stages_text(g.last_run) + " passed");
  if (!f.limit.empty()) e.notes.push_back("limit: " + f.limit);

  if (f.must_pass()) {
    e.verdict = g.rejected() ? Verdict::Fail : Verdict::Pass;
  } else if (!breaking) {
    e.verdict = Verdict::Pass;  // a documented limit: shown, not required
  } else if (g.rejected()) {
    e.verdict = index_of(*g.rejected_at) <= index_of(*f.expected_stage) ? Verdict::Pass : Verdict::Fail;
    if (e.verdict == Verdict::Fail)
      e.notes.push_back("rejected only at stage " + std::string(to_string(*g.rejected_at)) + ", expected by " +
                        to_string(*f.expected_stage));
  } else {
    // Missed: a failing result, unless the stages run stopped before the one expected to reject it.
    e.verdict = index_of(g.last_run) >= index_of(*f.expected_stage) ? Verdict::Fail : Verdict::Inconclusive;
  }
  return e;
}

Evidence kill_rate_evidence(const std::vector<Evidence>& faults, std::uint64_t seed) {
  Evidence e = make_evidence("sensitivity.kill_rate", "afsmc gate --quick, no baseline", {},
                             "the gate rejects every fault that breaks tracking or the stability argument (target "
                             ">= 95 %: here every one) and accepts the unmodified study and every harmless change "
                             "(target 0 rejected)");
  e.strength = Strength::Sampled;  // a fixed, seeded sample of changes, not every possible change
  e.seed = seed;
  int n = 0, killed = 0, killed_fail = 0, breaking = 0, breaking_killed = 0, missed = 0;
  int harmless = 0, harmless_rejected = 0;
  Verdict v = Verdict::Pass;
  std::string false_alarms;
  for (const Evidence& f : faults) {
    v = combine(v, f.verdict);
    if (f.figures.at("control") > 0) continue;
    const bool k = f.figures.at("rejected") > 0;
    if (f.figures.at("harmless") > 0) {
      ++harmless;
      harmless_rejected += k;
      if (k) false_alarms.append(false_alarms.empty() ? "" : ", ").append(f.id);
      continue;
    }
    ++n;
    killed += k;
    killed_fail += f.figures.at("rejected_by_fail") > 0;
    if (f.figures.at("breaking") > 0) {
      ++breaking;
      breaking_killed += k;
    }
    if (f.verdict == Verdict::Fail) ++missed;
  }
  e.samples = static_cast<std::size_t>(n + harmless);
  e.worst_label =
      "changes the gate got wrong (a breaking fault missed, a harmless change or the unmodified study "
      "rejected)";
  e.worst = missed + harmless_rejected;
  for (const Evidence& f : faults)
    if (f.figures.at("control") > 0 && f.verdict == Verdict::Fail) e.worst += 1;
  e.tolerance = 0.0;
  e.figures["faults"] = n;
  e.figures["killed"] = killed;
  e.figures["killed_by_fail"] = killed_fail;
  e.figures["killed_by_inconclusive"] = killed - killed_fail;
  e.figures["kill_rate"] = n > 0 ? static_cast<double>(killed) / n : std::nan("");
  e.figures["breaking"] = breaking;
  e.figures["breaking_killed"] = breaking_killed;
  e.figures["breaking_kill_rate"] = breaking > 0 ? static_cast<double>(breaking_killed) / breaking : std::nan("");
  e.figures["harmless"] = harmless;
  e.figures["harmless_rejected"] = harmless_rejected;
  e.figures["false_alarm_rate"] = harmless > 0 ? static_cast<double>(harmless_rejected) / harmless : std::nan("");
  e.verdict = n + harmless > 0 ? v : Verdict::Inconclusive;
  e.notes.push_back(std::to_string(killed) + " of " + std::to_string(n) + " faults rejected (" +
                    std::to_string(killed_fail) + " by a FAIL, " + std::to_string(killed - killed_fail) +
                    " by an INCONCLUSIVE: the gate fails closed); " + std::to_string(breaking_killed) + " of " +
                    std::to_string(breaking) + " that break tracking or the stability argument");
  if (harmless > 0)
    e.notes.push_back(std::to_string(harmless_rejected) + " of " + std::to_string(harmless) +
                      " harmless changes rejected (false alarms" + (false_alarms.empty() ? "" : ": " + false_alarms) +
                      ")");
  return e;
}

std::vector<Fault> campaign_faults(const study::Study& base, const CampaignOptions& o) {
  study::validate(base);
  std::vector<Fault> faults = fault_campaign(base, o.seed);
  for (Fault& h : harmless_changes(base, o.seed)) faults.push_back(std::move(h));
  for (const std::string& id : o.only)
    if (std::none_of(faults.begin(), faults.end(), [&](const Fault& f) { return f.id == id; }))
      throw InputError("--only", "no fault named \"" + id + "\"");
  if (!o.only.empty())
    std::erase_if(faults,
                  [&](const Fault& f) { return std::find(o.only.begin(), o.only.end(), f.id) == o.only.end(); });
  return faults;
}

namespace {

// One fault's staged gate, as bytes from a worker process: its evidence (lossless JSON), the stage the gate
// stopped after, whether it rejected, and the wall seconds.
std::string run_fault(const Fault& f, const CampaignOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const StagedOutcome g = staged_gate(f.study, o.last);
  ByteWriter w;
  w.str(evidence_lossless(fault_evidence(f, g, o.last, o.seed)).dump());
  w.str(to_string(g.last_run));
  w.u64(g.rejected() ? 1 : 0);
  w.f64(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return w.bytes();
}

}  // namespace

Campaign run_campaign(const study::Study& base, const CampaignOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Fault> faults = campaign_faults(base, o);
  for (const Fault& f : faults)
    study::validate(f.study);  // a fault is a valid configuration: the gate, not the parser, must catch it
  std::size_t done = 0;
  const std::vector<std::string> parts = run_in_processes(
      faults.size(), worker_count(o.workers), [&](std::size_t i) { return run_fault(faults[i], o); },
      [&](std::size_t i) {
        if (o.progress)
          *o.progress << "afsmc: sensitivity " << faults[i].id << " done (" << ++done << " of " << faults.size() << ")"
                      << std::endl;
      });
  Campaign c;
  c.group = {campaign::groups::kSensitivity, "How much this gate would catch", false, {}};
  for (std::size_t i = 0; i < faults.size(); ++i) {
    ByteReader r(parts[i]);
    const std::string field = "sensitivity." + faults[i].id;
    c.group.items.push_back(campaign::evidence_from_json(nlohmann::json::parse(r.str()), field));
    const std::string last_run = r.str();
    const bool rejected = r.u64() != 0;
    const double s = r.f64();
    c.seconds.emplace_back(faults[i].id, s);
    if (o.progress)
      *o.progress << "afsmc: sensitivity " << faults[i].id << ": " << (rejected ? "rejected" : "accepted") << " after "
                  << last_run << " (" << afsmc::fmt_num(s, 3) << " s)" << std::endl;
  }
  c.group.items.push_back(kill_rate_evidence(c.group.items, o.seed));
  c.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return c;
}

}  // namespace afsmc::sensitivity
