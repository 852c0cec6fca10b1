// Same configuration and seeds => the same report bytes (apart from timings.md), on a small study that
// runs every component; and the comparison is sensitive: another seed changes the bytes.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign/collect.hpp"
#include "reports/markdown.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using namespace afsmc::campaign;

namespace {

// Every component, but small: sign switching (8 search cells instead of 56), short scenarios, few starts,
// Ipopt iterations, samples, cases and runs.
study::Study small_study() {
  study::Study s = study::default_study();
  s.name = "small";
  s.controller.switching.kind = control::Switching::Sign;
  for (auto& sc : s.scenarios) sc.duration = 0.3;
  s.proof.starts = 1;
  s.proof.samples = 64;
  s.proof.max_iterations = 25;  // every verdict in the report is as at 50, at 2/3 of the Ipopt time
  s.properties.cases = 3;
  s.monte_carlo.runs = 3;
  s.monte_carlo.threads = 2;
  s.certify.max_boxes = 300;  // the certificates run (and must be deterministic), on a small budget
  return s;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("two runs of the same study give byte-identical report files", "[report][determinism]") {
  const study::Study s = small_study();
  CollectOptions o;
  o.record_git_commit = false;
  const Collected a = collect(s, o);
  // The second run without the proof thread: the scheduling does not change a byte either.
  CollectOptions sequential = o;
  sequential.parallel = false;
  const Collected b = collect(s, sequential);
  const auto fa = render_report(a.results, RenderOptions{});
  const auto fb = render_report(b.results, RenderOptions{});
  REQUIRE(fa.size() == fb.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    INFO(fa[i].path);
    CHECK(fa[i].path == fb[i].path);
    CHECK(fa[i].content == fb[i].content);
  }

  // Written to two directories: stability.md identical; the timings in their own file.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "afsmc_test_campaign_determinism";
  fs::remove_all(dir);
  write_report((dir / "a").string(), a.results, a.timings, RenderOptions{});
  write_report((dir / "b").string(), b.results, b.timings, RenderOptions{});
  CHECK(read_text(dir / "a" / "stability.md") == read_text(dir / "b" / "stability.md"));
  CHECK(read_text(dir / "a" / "results.json") == read_text(dir / "b" / "results.json"));
  CHECK(fs::exists(dir / "a" / "timings.md"));
  CHECK(read_text(dir / "a" / "timings.md").find("proof obligations") != std::string::npos);
  REQUIRE(a.results.group("certificates"));
  CHECK(a.results.group("certificates")->items.size() == 11);  // C.* and R.*
  CHECK(read_text(dir / "a" / "stability.md").find("(timings.md)") != std::string::npos);
  fs::remove_all(dir);

  // The comparison can fail: a changed number changes the bytes (stability.md shows 4 significant digits,
  // results.json every digit).
  Results changed = a.results;
  changed.runs.front().metrics.joint[0].iae *= 2.0;
  CHECK(render_stability_md(changed, RenderOptions{}) != render_stability_md(a.results, RenderOptions{}));
  Results tiny = a.results;
  tiny.runs.front().metrics.joint[0].iae *= 1.0 + 1e-12;
  CHECK(render_report(tiny, RenderOptions{}).back().content !=
        render_report(a.results, RenderOptions{}).back().content);
}
