// reports/ci-example.md's GitHub Actions workflow is what a user copies: every file it names must ship with
// the repository, its `paths:` filter must cover every folder a verdict rests on, and its gate step must be the
// shipped scripts/gate-pr.sh, whose line .ci/run reads out of the example and runs (so the example cannot rot).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::filesystem::path example_root() { return std::filesystem::path(AFSMC_SOURCE_DIR); }

std::string example_file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The first ```yaml block after `heading`.
std::string workflow_block_after(const std::string& md, const std::string& heading) {
  const auto h = md.find(heading);
  REQUIRE(h != std::string::npos);
  const auto open = md.find("```yaml\n", h);
  REQUIRE(open != std::string::npos);
  const auto body = open + 8;
  const auto close = md.find("```", body);
  REQUIRE(close != std::string::npos);
  return md.substr(body, close - body);
}

// The repository files a block names (configs/..., scripts/..., .ci/...) that do not exist under `root`.
std::set<std::string> files_not_shipped(const std::string& block, const std::filesystem::path& root) {
  static const std::regex file(R"(((configs|scripts|\.ci)/[A-Za-z0-9_./-]+\.(toml|sh|json)))");
  std::set<std::string> missing;
  for (auto it = std::sregex_iterator(block.begin(), block.end(), file); it != std::sregex_iterator(); ++it)
    if (!std::filesystem::exists(root / (*it)[1].str())) missing.insert((*it)[1].str());
  return missing;
}

}  // namespace

TEST_CASE("the CI example's workflow names shipped files, filters on every folder and runs the shipped gate step",
          "[report]") {
  const std::string md = example_file_text(example_root() / "reports/ci-example.md");
  const std::string workflow = workflow_block_after(md, "## GitHub Actions");
  INFO(workflow);
  CHECK(files_not_shipped(workflow, example_root()).empty());
  // Every folder of sources the gate's binary is built from, and the configurations and scripts it runs.
  std::set<std::string> folders{"configs", "scripts"};
  for (const auto& d : std::filesystem::directory_iterator(example_root())) {
    const std::string name = d.path().filename().string();
    if (!d.is_directory() || name == "tests" || name == "bench" || name.rfind("build", 0) == 0) continue;
    if (std::filesystem::exists(d.path() / "CMakeLists.txt")) folders.insert(name);
  }
  CHECK(folders.count("campaign") == 1);
  for (const auto& folder : folders) {
    INFO(folder);
    CHECK(workflow.find("\"" + folder + "/**\"") != std::string::npos);
  }
  CHECK(workflow.find("run: bash scripts/gate-pr.sh \"$CONFIG\"") != std::string::npos);
  CHECK(workflow.find("--quick") == std::string::npos);  // the full gate on pull requests
  // .ci/run reads that step out of the example.
  const std::string ci = example_file_text(example_root() / ".ci/run");
  CHECK(ci.find("reports/ci-example.md") != std::string::npos);
  CHECK(ci.find("gate-pr") != std::string::npos);
  // The file check can fail: a workflow naming a file the repository lacks.
  CHECK(files_not_shipped("run: afsmc gate --config configs/my-arm.toml --baseline configs/baselines/my-arm.json",
                          example_root()) ==
        std::set<std::string>{"configs/baselines/my-arm.json", "configs/my-arm.toml"});
}
