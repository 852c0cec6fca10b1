// The link from a check to the paper's equations is data (Evidence::paper_items), set where the check is
// defined. These tests show that the traceability reads that data and not the `equation` text, that the data
// survives results.json, and that the text people read names the same items as the data (a reader of the
// text, kept here only to catch the two drifting apart).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "campaign/evidence_from_json.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "reports/errata.hpp"
#include "reports/traceability.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using namespace afsmc::campaign;

namespace {

// The equation numbers a tag names: "eq. (1)-(2)" -> {1, 2}, "eqs. (5)-(10)" -> {5..10}.
std::vector<int> numbers_in(const std::string& tag) {
  std::vector<std::pair<std::size_t, int>> numbers;  // position of '(' and the number inside
  for (std::size_t i = 0; i < tag.size(); ++i) {
    if (tag[i] != '(') continue;
    std::size_t j = i + 1;
    int n = 0;
    while (j < tag.size() && std::isdigit(static_cast<unsigned char>(tag[j]))) n = n * 10 + (tag[j++] - '0');
    if (j > i + 1 && j < tag.size() && tag[j] == ')') numbers.push_back({i, n});
  }
  std::vector<int> out;
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    out.push_back(numbers[k].second);
    if (k + 1 == numbers.size()) continue;
    const std::size_t close = tag.find(')', numbers[k].first);
    const std::string between = tag.substr(close + 1, numbers[k + 1].first - close - 1);
    if (between == "-" || between == "\xE2\x80\x93")
      for (int x = numbers[k].second + 1; x < numbers[k + 1].second; ++x) out.push_back(x);
  }
  return out;
}

// The items a tag's text names, in the paper's order.
PaperItems items_named_by(const std::string& tag) {
  PaperItems out;
  const auto eqs = numbers_in(tag);
  const bool speaks_of_equations = tag.find("eq") != std::string::npos;
  for (const auto& [item, name] : kPaperItemNames) {
    const std::string n = name;
    bool named = false;
    if (n.rfind("eq. (", 0) == 0)
      named = speaks_of_equations && std::count(eqs.begin(), eqs.end(), std::stoi(n.substr(5))) > 0;
    else if (item == PaperItem::Figure2) named = tag.find("Figure 2") != std::string::npos;
    else named = tag.find(n) != std::string::npos;
    if (named) out.push_back(item);
  }
  return out;
}

std::string names_of(const PaperItems& items) {
  std::string s;
  for (PaperItem p : items) s += std::string(s.empty() ? "" : ", ") + to_string(p);
  return "{" + s + "}";
}

void collect(const nlohmann::json& j, std::vector<const nlohmann::json*>& out) {
  if (j.is_object()) {
    if (j.contains("equation") && j.contains("id")) out.push_back(&j);
    for (const auto& [k, v] : j.items()) collect(v, out);
  } else if (j.is_array()) {
    for (const auto& v : j) collect(v, out);
  }
}

}  // namespace

TEST_CASE("paper items: every name is unique and reads back", "[paper_items]") {
  std::set<std::string> seen;
  for (const auto& [item, name] : kPaperItemNames) {
    CHECK(seen.insert(name).second);
    REQUIRE(paper_item_from_string(name).has_value());
    CHECK(*paper_item_from_string(name) == item);
  }
  CHECK_FALSE(paper_item_from_string("eq. (11)").has_value());
  CHECK(equations(5, 10) ==
        PaperItems{PaperItem::Eq5, PaperItem::Eq6, PaperItem::Eq7, PaperItem::Eq8, PaperItem::Eq9, PaperItem::Eq10});
  CHECK_THROWS(equations(0, 3));
}

TEST_CASE("paper items survive results.json, and an unknown item is refused by name", "[paper_items]") {
  Evidence e = make_evidence("x", "eqs. (3), (7)", {PaperItem::Eq3, PaperItem::Eq7}, "claim");
  const nlohmann::json j = evidence_lossless(e);
  CHECK(j.at("paper_items") == nlohmann::json::array({"eq. (3)", "eq. (7)"}));
  CHECK(evidence_from_json(j, "$").paper_items == e.paper_items);
  nlohmann::json bad = j;
  bad["paper_items"] = nlohmann::json::array({"eq. (3)", "eq. (77)"});
  try {
    (void)evidence_from_json(bad, "$");
    FAIL("an unknown paper item was accepted");
  } catch (const InputError& err) {
    CHECK(err.field() == "$.paper_items[1]");
  }
  nlohmann::json missing = j;
  missing.erase("paper_items");
  CHECK_THROWS_AS(evidence_from_json(missing, "$"), InputError);
}

TEST_CASE("the traceability follows the data, not the equation text", "[paper_items]") {
  auto r = test::results();
  // Text says eq. (3), data says eq. (4): the row of eq. (4) lists it, the row of eq. (3) does not.
  r.groups.front().items.push_back(make_evidence("text.says.3", "eq. (3)", {PaperItem::Eq4}, "c"));
  const auto rows = trace(r);
  auto row = [&](PaperItem p) {
    return std::find_if(rows.begin(), rows.end(), [&](const TraceRow& x) { return x.item.id == p; });
  };
  auto lists = [&](PaperItem p, const std::string& id) {
    const auto it = row(p);
    REQUIRE(it != rows.end());
    return std::any_of(it->evidence.begin(), it->evidence.end(), [&](const auto& ge) { return ge.second->id == id; });
  };
  CHECK(lists(PaperItem::Eq4, "text.says.3"));
  CHECK_FALSE(lists(PaperItem::Eq3, "text.says.3"));
  CHECK(row(PaperItem::Eq1)->item.item == "eq. (1)");
}

TEST_CASE("the reader of tags used below understands ranges and lists", "[paper_items]") {
  CHECK(items_named_by("eq. (1)-(2): velocity terms from M") == PaperItems{PaperItem::Eq1, PaperItem::Eq2});
  CHECK(items_named_by("eqs. (5)-(10)") == equations(5, 10));
  CHECK(items_named_by("eq. (4), Figure 2: output range") == PaperItems{PaperItem::Eq4, PaperItem::Figure2});
  CHECK(items_named_by("Section 4, Figures 3-4") == PaperItems{PaperItem::Section4Constant});
  CHECK(items_named_by("M(q) symmetric").empty());
}

TEST_CASE("the committed report's evidence and the errata name in their text the items their data names",
          "[paper_items]") {
  std::ifstream in(std::filesystem::path(AFSMC_SOURCE_DIR) / "reports/default/results.json");
  REQUIRE(in.good());
  const nlohmann::json results = nlohmann::json::parse(in);
  std::vector<const nlohmann::json*> evidence;
  collect(results, evidence);
  REQUIRE(evidence.size() > 50);
  std::size_t linked = 0;
  for (const nlohmann::json* e : evidence) {
    const Evidence ev = evidence_from_json(*e, "$");
    INFO(ev.id << " [" << ev.equation << "]: data " << names_of(ev.paper_items));
    CHECK(ev.paper_items == items_named_by(ev.equation));
    linked += ev.paper_items.empty() ? 0 : 1;
  }
  CHECK(linked > evidence.size() / 2);
  for (const auto& er : errata_list()) {
    INFO(er.place);
    CHECK(er.paper_items == items_named_by(er.place));
  }
}
