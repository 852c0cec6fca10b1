// afsmc config: loads and checks a study configuration; --print shows the effective configuration
// (every key, the omitted ones with their defaults) as canonical TOML that loads back to the same study.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "common/errors.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct ConfigOptions {
  std::string config;  // empty: the built-in default (= configs/default.toml)
  bool print = false;
};

int run_config(const ConfigOptions& o) {
  const study::Study s = load_study(o.config);  // InputError -> exit 2, IoError -> exit 4
  if (o.print) {
    std::cout << study::to_toml(s);
    return kExitOk;
  }
  std::cout << "configuration ok: study \"" << s.name << "\" from "
            << (o.config.empty() ? std::string("the built-in default") : o.config) << "; scenarios:";
  for (const auto& sc : s.scenarios) std::cout << " " << sc.name;
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

void add_config_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "config", "Check a study configuration; --print shows the effective configuration", run_config);
  sub->add_flag("--print", opts->print, "print the effective configuration as TOML (every key, defaults filled in)");
}

}  // namespace afsmc::cli
