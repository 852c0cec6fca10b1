#pragma once
// How a subcommand plugs into `afsmc`: add_*_command() creates the CLI11 subcommand with its options and,
// when it is selected, stores in `action` the function that runs it and returns the exit code.
// Exceptions thrown by the action are mapped to exit codes in main.cpp (common/errors.hpp).
#include <CLI/CLI.hpp>
#include <functional>

namespace afsmc::cli {

using Action = std::function<int()>;

void add_model_command(CLI::App& app, Action& action);
void add_config_command(CLI::App& app, Action& action);
void add_simulate_command(CLI::App& app, Action& action);
void add_prove_command(CLI::App& app, Action& action);
void add_check_command(CLI::App& app, Action& action);
void add_report_command(CLI::App& app, Action& action);
void add_gate_command(CLI::App& app, Action& action);
void add_baseline_command(CLI::App& app, Action& action);
void add_sensitivity_command(CLI::App& app, Action& action);
void add_tune_command(CLI::App& app, Action& action);
void add_merge_command(CLI::App& app, Action& action);
void add_reach_command(CLI::App& app, Action& action);
void add_check_certificate_command(CLI::App& app, Action& action);
void add_eval_command(CLI::App& app, Action& action);
void add_margins_command(CLI::App& app, Action& action);
void add_enclose_command(CLI::App& app, Action& action);

}  // namespace afsmc::cli
