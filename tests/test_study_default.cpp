// The built-in default study equals configs/default.toml, the file writes out every key, and every shipped
// configuration loads and says what its name promises.
#include <toml++/toml.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "common/errors.hpp"
#include "study/load.hpp"
#include "study/validate.hpp"
#include "test_study_toml_leaves.hpp"

using namespace afsmc;
using study::Study;

namespace {

std::string source_dir() { return AFSMC_SOURCE_DIR; }
std::string config_path(const std::string& name) { return source_dir() + "/configs/" + name; }

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("configs/default.toml equals the built-in default study", "[study]") {
  const Study from_file = study::load_study(config_path("default.toml"));
  const Study built_in = study::default_study();
  CHECK(from_file == built_in);
  // The comparison sees a single changed value (so the check above can fail).
  Study changed = built_in;
  changed.scenarios[1].disturbance.seed += 1;
  CHECK_FALSE(from_file == changed);
}

TEST_CASE("configs/default.toml writes out every key of the schema and no other", "[study]") {
  const auto in_file = test::leaf_keys(read_file(config_path("default.toml")));
  const auto in_schema = test::leaf_keys(study::to_toml(study::default_study()));
  std::set<std::string> missing, extra;
  for (const auto& k : in_schema)
    if (!in_file.count(k)) missing.insert(k);
  for (const auto& k : in_file)
    if (!in_schema.count(k)) extra.insert(k);
  INFO("keys of the schema that configs/default.toml omits: " << Catch::Detail::stringify(missing));
  INFO("keys of configs/default.toml the schema does not know: " << Catch::Detail::stringify(extra));
  CHECK(missing.empty());
  CHECK(extra.empty());
  CHECK(in_schema.size() > 100);  // the walk saw the whole document, not an empty one
}

TEST_CASE("the built-in default passes its own validation and has the Section 4 scenarios", "[study]") {
  const Study s = study::default_study();
  CHECK_NOTHROW(study::validate(s));
  const auto& c = study::find_scenario(s, "constant");
  CHECK(c.q0 == Vec3<double>(0.01, 0.01, 0.01));
  CHECK(c.qd0 == Vec3<double>::Zero());
  CHECK(c.trajectory.kind == control::TrajectoryKind::Constant);
  CHECK(c.trajectory.target == Vec3<double>(std::numbers::pi / 3, std::numbers::pi / 2, std::numbers::pi));
  CHECK(c.disturbance.kind == control::DisturbanceKind::None);
  CHECK(c.duration == 5.0);
  const auto& u = study::find_scenario(s, "uncertain");
  CHECK(u.trajectory.kind == control::TrajectoryKind::Uncertain);
  CHECK(u.disturbance.kind == control::DisturbanceKind::Noise);
  CHECK(u.duration == 5.0);
  CHECK(u.disturbance.seed != u.trajectory.seed);  // independent draws
  CHECK_THROWS_AS(study::find_scenario(s, "figure7"), InputError);
}

TEST_CASE("every shipped configuration loads and round-trips", "[study]") {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_dir() + "/configs")) {
    if (entry.path().extension() != ".toml") continue;
    ++n;
    INFO(entry.path().string());
    Study s;
    REQUIRE_NOTHROW(s = study::load_study(entry.path().string()));
    CHECK(study::parse_study(study::to_toml(s), "printed.toml") == s);
  }
  CHECK(n >= 4);  // default, paper-printed, smc, ctc
}

TEST_CASE("configs/paper-printed.toml is the print verbatim and the default otherwise", "[study]") {
  Study s = study::load_study(config_path("paper-printed.toml"));
  CHECK(s.name == "paper-printed");
  CHECK(s.plant.variant == model::Variant::Printed);
  CHECK(s.controller.nominal_variant == model::Variant::Printed);
  CHECK(s.controller.law == control::Law::Printed);
  CHECK(s.controller.switching.kind == control::Switching::Sign);
  CHECK(s.controller.kind == control::ControllerKind::Afsmc);
  const Study d = study::default_study();
  s.name = d.name;
  s.description = d.description;
  s.plant.variant = d.plant.variant;
  s.controller.nominal_variant = d.controller.nominal_variant;
  s.controller.law = d.controller.law;
  s.controller.switching.kind = d.controller.switching.kind;
  CHECK(s == d);
}

TEST_CASE("configs/smc.toml and configs/ctc.toml change only the controller kind", "[study]") {
  const Study d = study::default_study();
  for (const auto& [file, kind] :
       {std::pair{"smc.toml", control::ControllerKind::Smc}, std::pair{"ctc.toml", control::ControllerKind::Ctc}}) {
    INFO(file);
    Study s = study::load_study(config_path(file));
    CHECK(s.controller.kind == kind);
    s.controller.kind = d.controller.kind;
    s.name = d.name;
    s.description = d.description;
    CHECK(s == d);
  }
}
