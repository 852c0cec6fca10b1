#pragma once
// How a subcommand plugs into `afsmc`: add_*_command() creates the CLI11 subcommand with its options and,
// when it is selected, stores in `action` the function that runs it and returns the exit code.
// Exceptions thrown by the action are mapped to exit codes in main.cpp (common/errors.hpp).
#include <CLI/CLI.hpp>
#include <functional>

namespace afsmc::cli {

using Action = std::function<int()>;

void add_model_command(CLI::App& app, Action& action);     // issue 2
void add_config_command(CLI::App& app, Action& action);    // issue 3
void add_simulate_command(CLI::App& app, Action& action);  // issue 4
void add_prove_command(CLI::App& app, Action& action);     // issue 5
void add_check_command(CLI::App& app, Action& action);     // issue 6
void add_report_command(CLI::App& app, Action& action);    // issue 7
void add_gate_command(CLI::App& app, Action& action);      // issue 7
void add_baseline_command(CLI::App& app, Action& action);  // issue 7
void add_sensitivity_command(CLI::App& app, Action& action);  // issue 17
void add_tune_command(CLI::App& app, Action& action);         // issue 15

}  // namespace afsmc::cli
