// The configuration names of the enums are the names the components print, so a value shown by one
// command can be pasted into a study file.
#include <catch2/catch.hpp>
#include <string>

#include "control/controller_config.hpp"
#include "model/model.hpp"
#include "study/enum_names.hpp"

using namespace afsmc;

namespace {
template <class E>
void check_same_names() {
  for (const auto& [value, name] : study::enum_names(E{})) {
    INFO(name);
    CHECK(std::string(to_string(value)) == name);  // control::to_string / model::to_string by ADL
    CHECK(std::string(study::name_of(value)) == name);
  }
}
}  // namespace

TEST_CASE("enum names in the configuration match the components' to_string", "[study]") {
  check_same_names<model::Variant>();
  check_same_names<control::ControllerKind>();
  check_same_names<control::Law>();
  check_same_names<control::Switching>();
  check_same_names<control::Membership>();
}

TEST_CASE("every enumerator has exactly one configuration name", "[study]") {
  // The tables list each enumerator once: name_of finds the listed name, and an unlisted value is "?".
  CHECK(study::enum_names(control::TrajectoryKind{}).size() == 4);
  CHECK(study::enum_names(control::DisturbanceKind{}).size() == 5);
  CHECK(std::string(study::name_of(control::DisturbanceKind::Step)) == "step");
  CHECK(std::string(study::name_of(sim::Mode::SampledData)) == "sampled-data");
  CHECK(std::string(study::name_of(static_cast<control::Law>(7))) == "?");
  CHECK(study::allowed_names<control::Switching>() == "sign, sat or tanh");
}
