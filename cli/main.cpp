// afsmc: the command-line entry point. Parses, dispatches, and maps every error to its exit code.
#include <iostream>
#include <new>

#include "cli/command.hpp"
#include "common/errors.hpp"
#include "common/text.hpp"

namespace {

// An empty value is bad input, never "absent": `--baseline "$UNSET"` must not switch the regression check off, nor
// `--shard ''` run a whole campaign. One check for every option of every subcommand (flags hold "true"), before
// any work.
void refuse_empty_values(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands())
    for (const CLI::Option* opt : sub->get_options())
      for (const std::string& value : opt->results())
        if (value.empty())
          throw afsmc::InputError(opt->get_name(), "empty value (give a value, or leave the option out)");
}

}  // namespace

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
  cli::add_sensitivity_command(app, action);
  cli::add_tune_command(app, action);
  cli::add_merge_command(app, action);
  cli::add_reach_command(app, action);
  cli::add_margins_command(app, action);
  cli::add_enclose_command(app, action);
  cli::add_check_certificate_command(app, action);
  cli::add_eval_command(app, action);

  // Every message may embed input (a value, a key, a path): printed escaped and cut (common/text.hpp).
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const CLI::ParseError& e) {
    std::cerr << "afsmc: bad input: " << printable_message(e.what()) << "\nRun with --help for more information.\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "afsmc: internal error: " << printable_message(e.what()) << "\n";
    return kExitInternal;
  }
  try {
    refuse_empty_values(app);
    return action ? action() : kExitInternal;
  } catch (const InputError& e) {
    std::cerr << "afsmc: bad input: " << printable_message(e.what()) << "\n";
    return kExitBadInput;
  } catch (const ModelError& e) {
    std::cerr << "afsmc: model error: " << printable_message(e.what()) << "\n";
    return kExitModelError;
  } catch (const IoError& e) {
    std::cerr << "afsmc: i/o error: " << printable_message(e.what()) << "\n";
    return kExitIoError;
  } catch (const std::bad_alloc&) {
    std::cerr << "afsmc: internal error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "afsmc: internal error: " << printable_message(e.what()) << "\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << "afsmc: internal error: an exception that is not a std::exception\n";
    return kExitInternal;
  }
}
