// Every error class of control/validate: the InputError names the key path and the reason.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "common/errors.hpp"
#include "control/validate.hpp"

using namespace afsmc;
using namespace afsmc::control;

namespace {

// Runs `f` and returns the InputError's field and message; fails the test if nothing is thrown.
std::string field_of(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return e.field();
  }
  FAIL("no InputError thrown");
  return "";
}

}  // namespace

TEST_CASE("default configurations are valid") {
  CHECK_NOTHROW(validate(ControllerConfig{}));
  CHECK_NOTHROW(validate(TrajectoryConfig{}));
  CHECK_NOTHROW(validate(DisturbanceConfig{}));
}

TEST_CASE("controller errors name the key path and the reason") {
  std::string msg;
  {
    ControllerConfig c;
    c.fuzzy.output[2] = 0.0;
    CHECK(field_of([&] { validate(c); }, &msg) == "controller.fuzzy.output[2]");
    CHECK(msg.find("must be > 0") != std::string::npos);
  }
  {
    ControllerConfig c;
    c.switching.phi[1] = -0.1;
    CHECK(field_of([&] { validate(c); }, &msg) == "controller.switching.phi[1]");
    CHECK(msg.find("must be > 0") != std::string::npos);
    c.switching.kind = Switching::Tanh;
    CHECK(field_of([&] { validate(c); }) == "controller.switching.phi[1]");
    c.switching.kind = Switching::Sign;  // sign(s) does not use φ
    CHECK_NOTHROW(validate(c));
  }
  {
    ControllerConfig c;
    c.switching.K[0] = -1.0;
    CHECK(field_of([&] { validate(c); }) == "controller.switching.K[0]");
    c.switching.K[0] = std::numeric_limits<double>::infinity();
    CHECK(field_of([&] { validate(c); }, &msg) == "controller.switching.K[0]");
    CHECK(msg.find("finite") != std::string::npos);
    c.switching.K[0] = 0.0;  // K = 0 is allowed (no switching term)
    CHECK_NOTHROW(validate(c));
  }
  {
    ControllerConfig c;
    c.fuzzy.e_universe[2] = 0.0;
    CHECK(field_of([&] { validate(c); }) == "controller.fuzzy.e_universe[2]");
  }
  {
    ControllerConfig c;
    c.fuzzy.ed_universe[0] = -2.0;
    CHECK(field_of([&] { validate(c); }) == "controller.fuzzy.ed_universe[0]");
  }
  {
    ControllerConfig c;
    c.fuzzy.rules[3][4] = 5;
    CHECK(field_of([&] { validate(c); }, &msg) == "controller.fuzzy.rules[3][4]");
    CHECK(msg.find("0..4") != std::string::npos);
    c.fuzzy.rules[3][4] = -1;
    CHECK(field_of([&] { validate(c); }) == "controller.fuzzy.rules[3][4]");
  }
  {
    ControllerConfig c;
    c.fuzzy.gaussian_width = 0.0;
    CHECK(field_of([&] { validate(c); }) == "controller.fuzzy.gaussian_width");
  }
  {
    ControllerConfig c;
    c.lambda[1] = 0.0;
    CHECK(field_of([&] { validate(c); }) == "controller.lambda[1]");
  }
  {
    ControllerConfig c;
    c.kp[2] = -5.0;
    CHECK(field_of([&] { validate(c); }) == "controller.kp[2]");
  }
  {
    ControllerConfig c;
    c.kd[0] = std::nan("");
    CHECK(field_of([&] { validate(c); }) == "controller.kd[0]");
  }
  {
    ControllerConfig c;
    c.nominal.m2 = -1.0;
    CHECK(field_of([&] { validate(c); }) == "controller.nominal.m2");
  }
  {
    ControllerConfig c;
    c.switching.phi[0] = 0.0;
    CHECK(field_of([&] { validate(c, "study.controllers.smc"); }) == "study.controllers.smc.switching.phi[0]");
  }
}

TEST_CASE("trajectory errors name the key path") {
  auto check = [](const std::function<void(TrajectoryConfig&)>& edit, const std::string& field) {
    TrajectoryConfig c;
    edit(c);
    CHECK(field_of([&] { validate(c); }) == field);
  };
  check([](TrajectoryConfig& c) { c.duration = 0.0; }, "trajectory.duration");
  check([](TrajectoryConfig& c) { c.target[1] = std::numeric_limits<double>::infinity(); }, "trajectory.target[1]");
  check([](TrajectoryConfig& c) { c.start[2] = std::nan(""); }, "trajectory.start[2]");
  check([](TrajectoryConfig& c) { c.amplitude[0] = -0.1; }, "trajectory.amplitude[0]");
  check([](TrajectoryConfig& c) { c.frequency[2] = -1.0; }, "trajectory.frequency[2]");
  check([](TrajectoryConfig& c) { c.perturbation_amplitude[1] = -0.1; }, "trajectory.perturbation_amplitude[1]");
  check([](TrajectoryConfig& c) { c.perturbation_bandwidth = 0.0; }, "trajectory.perturbation_bandwidth");
  check([](TrajectoryConfig& c) { c.components = -1; }, "trajectory.components");
}

TEST_CASE("disturbance errors name the key path") {
  auto check = [](const std::function<void(DisturbanceConfig&)>& edit, const std::string& field) {
    DisturbanceConfig c;
    edit(c);
    CHECK(field_of([&] { validate(c); }) == field);
  };
  check([](DisturbanceConfig& c) { c.amplitude[2] = -1.0; }, "disturbance.amplitude[2]");
  check([](DisturbanceConfig& c) { c.frequency[0] = std::nan(""); }, "disturbance.frequency[0]");
  check([](DisturbanceConfig& c) { c.bandwidth = -1.0; }, "disturbance.bandwidth");
  check([](DisturbanceConfig& c) { c.step_time = -0.5; }, "disturbance.step_time");
  check([](DisturbanceConfig& c) { c.components = 0; }, "disturbance.components");
}
