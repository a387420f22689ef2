#pragma once
// Error types and the exit codes they map to (docs/scenes.md "Exit codes").
#include <stdexcept>
#include <string>
#include <vector>

namespace pdsim {

enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,       // anything else
  kExitInvalidInput = 2,  // scene, override or plugin problem
  kExitNumerical = 3,     // NaN, Inf, instability
  kExitNotConverged = 4,  // a static solver stopped above its tolerance (solver.allow_unconverged = false)
  kExitSigint = 130,
  kExitSigterm = 143,
};

// The classes below have their destructors defined in the framework library
// (errors.cpp), which anchors their vtables there: an exception thrown by a
// plugin stays valid after the plugin's library is unloaded.

// Bad input: a scene, an override, a plugin library.  Carries one or more
// fully formatted messages ("file:line:col: ..."), all of which are printed.
class InputError : public std::runtime_error {
 public:
  ~InputError() override;
  explicit InputError(std::string message) : std::runtime_error(message), messages_{std::move(message)} {}
  explicit InputError(std::vector<std::string> messages)
      : std::runtime_error(messages.empty() ? std::string("invalid input") : messages.front()),
        messages_(std::move(messages)) {}
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

// A plugin library that is missing, broken, of another ABI, or that threw.
class PluginError : public InputError {
 public:
  using InputError::InputError;
  ~PluginError() override;
};

// The run failed numerically: NaN/Inf or an unstable step.  The message names
// the step, the point and the field.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~NumericalError() override;
};

// An output file or directory could not be written.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~OutputError() override;
};

}  // namespace pdsim
