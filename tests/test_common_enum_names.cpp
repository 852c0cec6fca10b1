// The name tables of the output enumerations: each names its enumerators in order (a static_assert beside
// the table), and a value outside the table reads as the table's fail-closed default.
#include <catch2/catch.hpp>

#include "check/rules.hpp"
#include "common/enum_names.hpp"
#include "common/evidence.hpp"
#include "reports/traceability.hpp"
#include "tuning/evaluate.hpp"

using namespace afsmc;

namespace {
enum class Three { A, B, C };
}  // namespace

TEST_CASE("names_in_order refuses a table that skips or reorders an enumerator") {
  constexpr EnumNames<Three, 3> in_order{{{Three::A, "a"}, {Three::B, "b"}, {Three::C, "c"}}};
  constexpr EnumNames<Three, 3> reordered{{{Three::A, "a"}, {Three::C, "c"}, {Three::B, "b"}}};
  constexpr EnumNames<Three, 2> skipped{{{Three::A, "a"}, {Three::C, "c"}}};
  STATIC_REQUIRE(names_in_order(in_order));
  STATIC_REQUIRE_FALSE(names_in_order(reordered));
  STATIC_REQUIRE_FALSE(names_in_order(skipped));
}

TEST_CASE("an output enumeration's value outside its table reads as the fail-closed default") {
  CHECK(std::string(check::to_string(static_cast<check::Finding>(7))) == "FAILS");
  CHECK(std::string(to_string(static_cast<Verdict>(7))) == "INCONCLUSIVE");
  CHECK(std::string(reports::to_string(static_cast<reports::StatementStatus>(7))) == "undecided");
  CHECK(std::string(reports::to_string(static_cast<reports::FaultKind>(7))) == "error");
  CHECK(std::string(tuning::to_string(static_cast<tuning::Outcome>(7))) == "?");
  CHECK(std::string(check::to_string(check::Finding::Unchecked)) == "UNCHECKED");
  CHECK(std::string(reports::to_string(reports::FaultKind::DependsOnParameters)) == "depends on unstated parameters");
}
