// The committed report (reports/default/) is not stale: regenerated with the same settings
// (reports/committed_report.hpp), every file has the committed bytes, and nothing is missing or left over.
// timings.md is the exception: it is never committed.
//
// The full regeneration runs the proof obligations (minutes of Ipopt even in quick mode), so it is tagged
// [long]. The default run regenerates everything else and takes the obligations' evidence from the
// committed results.json: it catches every change of the model, simulation, properties, claims, errata and
// rendering, but not a change of the obligations' numbers alone.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "campaign/campaign.hpp"
#include "campaign/evidence_from_json.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "reports/committed_report.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using namespace afsmc::campaign;

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "timings.md")  // written beside, never committed
      out.insert(fs::relative(e.path(), dir).generic_string());
  return out;
}

// Number of files that differ from (or are missing in) the committed copy; each is named in a warning.
std::size_t compare_with_committed(const CommittedReportSpec& spec, const Results& fresh_results) {
  const fs::path committed = fs::path(AFSMC_SOURCE_DIR) / spec.directory;
  const auto fresh = render_report(fresh_results, spec.render);
  std::set<std::string> expected;
  std::size_t stale = 0;
  for (const auto& f : fresh) {
    expected.insert(f.path);
    if (!fs::exists(committed / f.path) || read(committed / f.path) != f.content) {
      ++stale;
      WARN("stale or missing: " << spec.directory << "/" << f.path);
    }
  }
  for (const auto& f : files_under(committed)) {
    INFO("committed file that the report no longer produces: " << f);
    CHECK(expected.count(f) == 1);
  }
  return stale;
}

}  // namespace

TEST_CASE(
    "the committed report equals a fresh one, obligations and certificates from its results.json (regenerate: afsmc "
    "report --committed --out reports/default)",
    "[report][committed]") {
  const CommittedReportSpec spec = committed_report_spec();
  const fs::path committed = fs::path(AFSMC_SOURCE_DIR) / spec.directory;
  REQUIRE(fs::exists(committed / "results.json"));
  const auto obligations =
      group_from_results_json(nlohmann::json::parse(read(committed / "results.json")), "obligations");
  REQUIRE(obligations);
  REQUIRE_FALSE(obligations->items.empty());
  const auto certificates =
      group_from_results_json(nlohmann::json::parse(read(committed / "results.json")), "certificates");
  REQUIRE(certificates);
  REQUIRE_FALSE(certificates->items.empty());
  // The proof chain (C.*) and the trajectory sets (R.*) from the committed results; everything else computed.
  ProofChain chain{*obligations, *certificates};
  std::vector<Evidence> sets;
  auto& items = chain.certificates->items;
  for (auto it = items.begin(); it != items.end();)
    if (it->id.rfind("R.", 0) == 0) {
      sets.push_back(*it);
      it = items.erase(it);
    } else {
      ++it;
    }
  CampaignUnits units;
  units.partial = true;
  units.data[kProofChainUnit] = proof_chain_json(chain);
  units.data[kTrajectorySetsUnit] = trajectory_sets_json(sets);
  CollectOptions o = spec.collect;
  o.units = &units;
  CHECK(compare_with_committed(spec, collect(study::default_study(), o).results) == 0);
}

TEST_CASE("the committed report equals a fresh one, obligations and certificates included",
          "[report][committed][long]") {
  const CommittedReportSpec spec = committed_report_spec();
  CHECK(compare_with_committed(spec, collect(study::default_study(), spec.collect).results) == 0);
}

TEST_CASE("evidence read back from JSON renders the same", "[report]") {
  Evidence e = make_evidence("O9.bound", "eq. (9)", {PaperItem::Eq9}, "a | claim");
  e.verdict = Verdict::Fail;
  e.samples = 3;
  e.worst = 0.1 + 0.2;
  e.tolerance = std::nan("");
  e.counterexample["q"] = {1.0 / 3.0, -0.0, 1e-300};
  e.seed = 18446744073709551615ull;
  e.solver_status = {"Succeeded", "MaxIterations"};
  e.figures["beta1"] = 332.25;
  e.notes = {"n"};
  const Evidence back = evidence_from_json(nlohmann::json(e));
  CHECK(nlohmann::json(back).dump() == nlohmann::json(e).dump());
  CHECK(back.worst == e.worst);
  CHECK(back.counterexample.at("q")[0] == 1.0 / 3.0);
  CHECK(std::isnan(back.tolerance));
  CHECK_THROWS_AS(evidence_from_json(nlohmann::json::object()), InputError);
}
