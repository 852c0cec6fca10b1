#pragma once
// Errors that reach the user, each with the exit code the CLI maps it to.
#include <stdexcept>
#include <string>

namespace afsmc {

// Exit codes of every `afsmc` subcommand.
enum ExitCode : int {
  kExitOk = 0,          // all checks PASS (or the command did its job)
  kExitRejected = 1,    // a check FAILed or was INCONCLUSIVE (gate, prove, check)
  kExitBadInput = 2,    // malformed command line, configuration file or value
  kExitModelError = 3,  // the model cannot be evaluated at the given input (singular/indefinite M)
  kExitIoError = 4,     // a file could not be read or written
  kExitNextRound = 5,   // afsmc merge: merged, but the shared proof chain needs another round (--continue)
  kExitInternal = 70,   // a bug: an exception nobody expected
};

// Bad input: names the offending field (a key path like "controller.K" or an option like "--q").
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& reason)
      : std::runtime_error(field + ": " + reason), field_(std::move(field)), reason_(reason) {}
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string field_;
  std::string reason_;
};

// The model refuses the state: singular or indefinite mass matrix, non-finite values.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace afsmc
