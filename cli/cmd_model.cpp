// afsmc model: the model's matrices and its structural checks, at one state or over a box.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/limits.hpp"
#include "common/text.hpp"
#include "model/structural_checks.hpp"

namespace afsmc::cli {
namespace {

struct ModelOptions {
  std::string variant = "lagrangian";
  std::string q = "0.01,0.01,0.01";
  std::string qd = "0,0,0";
  bool json = false;
  bool box = false;
  std::optional<std::string> samples;  // strings, parsed strictly (parse_vector.hpp): CLI11 clamps and
  std::optional<std::string> seed;     // takes "" for the default
};

nlohmann::json to_json_vec(const Vec3<double>& v) { return {v[0], v[1], v[2]}; }
nlohmann::json to_json_mat(const Mat3<double>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

void print_matrix(std::ostream& os, const std::string& name, const Mat3<double>& m) {
  os << name << " =\n";
  for (int i = 0; i < 3; ++i) {
    os << "  [";
    for (int j = 0; j < 3; ++j) os << std::setw(16) << std::setprecision(9) << m(i, j);
    os << " ]\n";
  }
}
void print_vector(std::ostream& os, const std::string& name, const Vec3<double>& v) {
  os << name << " = [" << std::setprecision(9) << v[0] << ", " << v[1] << ", " << v[2] << "]\n";
}

void print_checks(std::ostream& os, const std::vector<Evidence>& checks) {
  os << "\n"
     << std::left << std::setw(26) << "check" << std::setw(14) << "verdict" << std::setw(10) << "points"
     << "worst ("
     << "tolerance)\n";
  for (const auto& e : checks) {
    os << std::left << std::setw(26) << e.id << std::setw(14) << to_string(e.verdict) << std::setw(10) << e.samples
       << std::setprecision(6) << e.worst << " (" << e.tolerance << ")  " << e.worst_label << "\n";
    for (const auto& n : e.notes) os << "    note: " << n << "\n";
  }
}

int run_model(const ModelOptions& o) {
  const auto variant = model::parse_variant(o.variant, "--variant");
  const std::uint64_t seed = seed_or(o.seed, 1);
  const auto samples = static_cast<std::size_t>(
      parse_optional_integer(o.samples, "--samples", 1, limits::kMaxBoxSamples).value_or(4096));
  // Validated with --box too, which does not use them: a value given is never silently ignored when wrong.
  const Vec3<double> q = parse_vec3(o.q, "--q");
  const Vec3<double> qd = parse_vec3(o.qd, "--qd");
  const model::Model<double> m(variant, model::Parameters<double>{});
  if (o.box) {
    const model::StateBox box;
    const auto checks = model::run_structural_checks(m, box, model::SampleSpec{samples, seed});
    if (o.json) {
      std::cout << nlohmann::json{{"variant", o.variant}, {"region", box.describe()}, {"checks", checks}}.dump(2)
                << "\n";
    } else {
      std::cout << "model variant: " << o.variant << "\nbox: " << box.describe() << "\nseed: " << seed << "\n";
      print_checks(std::cout, checks);
    }
    return overall(checks) == Verdict::Pass ? kExitOk : kExitRejected;
  }
  const auto checks = model::pointwise_checks(m, q, qd);
  const auto C = m.C(q, qd);
  if (o.json) {
    nlohmann::json j{{"variant", o.variant},
                     {"q", to_json_vec(q)},
                     {"qd", to_json_vec(qd)},
                     {"M", to_json_mat(m.M(q))},
                     {"h", to_json_vec(m.h(q, qd))},
                     {"G", to_json_vec(m.G(q))},
                     {"Mdot", to_json_mat(m.Mdot(q, qd))},
                     {"C", C ? to_json_mat(*C) : nlohmann::json(nullptr)},
                     {"mass_matrix_status", model::to_string(model::check_mass_matrix(m.M(q)).status)},
                     {"checks", checks}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "model variant: " << o.variant << "\n";
    print_vector(std::cout, "q", q);
    print_vector(std::cout, "qd", qd);
    print_matrix(std::cout, "M(q)", m.M(q));
    print_vector(std::cout, "h(q,qd)", m.h(q, qd));
    print_vector(std::cout, "G(q)", m.G(q));
    print_matrix(std::cout, "Mdot(q,qd)", m.Mdot(q, qd));
    if (C) print_matrix(std::cout, "C(q,qd)", *C);
    else std::cout << "C(q,qd): not defined by this variant (eq. 2 prints velocity terms only)\n";
    std::cout << "mass matrix: " << model::to_string(model::check_mass_matrix(m.M(q)).status) << "\n";
    print_checks(std::cout, checks);
  }
  // Not finite or singular: forward dynamics is undefined there (indefinite M is a finding of the checks).
  const model::MassStatus mass = model::check_mass_matrix(m.M(q)).status;
  if (mass == model::MassStatus::NonFinite || mass == model::MassStatus::Singular) {
    std::cerr << "afsmc: model error: " << model::to_string(mass) << " at q = " << format_number(q[0]) << ","
              << format_number(q[1]) << "," << format_number(q[2]) << "\n";
    return kExitModelError;
  }
  return overall(checks) == Verdict::Pass ? kExitOk : kExitRejected;
}

}  // namespace

void add_model_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_command(app, action, "model",
                                 "Print M, h, G, Mdot and the structural checks at a state (or over a box)", run_model);
  sub->add_option("--variant", opts->variant, "printed (eq. 2 verbatim) or lagrangian (consistent model)")
      ->check(CLI::IsMember({"printed", "lagrangian"}));
  sub->add_option("--q", opts->q, "joint positions theta1,q2,q3");
  sub->add_option("--qd", opts->qd, "joint velocities");
  add_json_flag(*sub, opts->json, "the matrices and the checks");
  sub->add_flag("--box", opts->box, "run the structural checks over the default state box instead of one state");
  sub->add_option("--samples", opts->samples, "random points of the box (after its 64 corners; default 4096)");
  add_seed_option(*sub, opts->seed, "the box sampling (default 1)");
}

}  // namespace afsmc::cli
