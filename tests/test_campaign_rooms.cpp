// The rooms of the evidence pipeline include one way only: campaign/ computes, gate/ judges what it computed,
// reports/ renders both; common/ and the data-only study/ sit below all three. An include against that order
// would let a renderer compute or the campaign depend on how it is shown.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// "file: #include "x/y.hpp"" for every include of `text` (the lines of `file`) under a forbidden folder.
std::vector<std::string> includes_against(const std::string& file, const std::string& text,
                                          const std::vector<std::string>& forbidden) {
  static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<std::string> found;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, include)) continue;
    for (const auto& f : forbidden)
      if (m[1].str().rfind(f + "/", 0) == 0) found.push_back(file + ": " + line);
  }
  return found;
}

std::vector<std::string> folder_includes_against(const std::string& folder, const std::vector<std::string>& forbidden) {
  std::vector<std::string> found;
  const fs::path dir = fs::path(AFSMC_SOURCE_DIR) / folder;
  REQUIRE(fs::is_directory(dir));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    ++files;
    std::ifstream f(entry.path());
    std::stringstream text;
    text << f.rdbuf();
    for (auto& hit : includes_against(folder + "/" + entry.path().filename().string(), text.str(), forbidden))
      found.push_back(std::move(hit));
  }
  CHECK(files > 0);
  return found;
}

}  // namespace

TEST_CASE("rooms: an include against the order is found", "[rooms]") {
  const std::string text =
      "#include <vector>\n#include \"campaign/results.hpp\"\n  #  include \"reports/markdown.hpp\"\n";
  const auto hits = includes_against("gate/x.cpp", text, {"reports"});
  REQUIRE(hits.size() == 1);
  CHECK(hits[0] == "gate/x.cpp:   #  include \"reports/markdown.hpp\"");
  CHECK(includes_against("gate/x.cpp", text, {"gate"}).empty());
  CHECK(includes_against("gate/x.cpp", "#include \"reportsx/a.hpp\"\n", {"reports"}).empty());
}

TEST_CASE("rooms: campaign/ computes without the gate or the report", "[rooms]") {
  const auto hits = folder_includes_against("campaign", {"gate", "reports"});
  INFO(Catch::Detail::stringify(hits));
  CHECK(hits.empty());
}

TEST_CASE("rooms: gate/ judges without the report", "[rooms]") {
  const auto hits = folder_includes_against("gate", {"reports"});
  INFO(Catch::Detail::stringify(hits));
  CHECK(hits.empty());
}

TEST_CASE("rooms: common/ and study/ sit below the rooms", "[rooms]") {
  for (const char* folder : {"common", "study"}) {
    const auto hits = folder_includes_against(folder, {"campaign", "gate", "reports", "cli"});
    INFO(folder << ": " << Catch::Detail::stringify(hits));
    CHECK(hits.empty());
  }
  // study/ is data: of proofs/ and certify/ it reads only their configurations' data headers, no algorithm.
  const std::set<std::string> data_headers{"proofs/region.hpp", "certify/certify_config.hpp"};
  std::vector<std::string> algorithms;
  for (const auto& hit : folder_includes_against("study", {"proofs", "certify", "enclose", "check", "tuning"})) {
    bool data = false;
    for (const auto& h : data_headers) data = data || hit.find("\"" + h + "\"") != std::string::npos;
    if (!data) algorithms.push_back(hit);
  }
  INFO(Catch::Detail::stringify(algorithms));
  CHECK(algorithms.empty());
}
