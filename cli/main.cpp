// afsmc: the command-line entry point. Parses, dispatches, and maps every error to its exit code.
#include <iostream>

#include "cli/command.hpp"
#include "common/errors.hpp"

int main(int argc, char** argv) {
  using namespace afsmc;
  CLI::App app{"afsmc-verify: checks of the AFSMC paper's model, controller and stability argument"};
  app.require_subcommand(1);
  cli::Action action;
  cli::add_model_command(app, action);
  cli::add_config_command(app, action);
  cli::add_simulate_command(app, action);
  cli::add_prove_command(app, action);
  cli::add_check_command(app, action);
  cli::add_report_command(app, action);
  cli::add_gate_command(app, action);
  cli::add_baseline_command(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints help or the message naming the bad argument
    return rc == 0 ? kExitOk : kExitBadInput;
  }
  try {
    return action ? action() : kExitInternal;
  } catch (const InputError& e) {
    std::cerr << "afsmc: bad input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ModelError& e) {
    std::cerr << "afsmc: model error: " << e.what() << "\n";
    return kExitModelError;
  } catch (const IoError& e) {
    std::cerr << "afsmc: i/o error: " << e.what() << "\n";
    return kExitIoError;
  } catch (const std::exception& e) {
    std::cerr << "afsmc: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
