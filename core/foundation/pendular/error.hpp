#pragma once
// Error types. InputError: the user's input is at fault (exit code 2); RunError: a run
// failed (exit code 1). Messages are one sentence naming the input, the value and
// what is allowed.
#include <stdexcept>
#include <string>

namespace pendular {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A bridge model that has no answer for the inputs it was given (for example a
// contact angle at or above 90 deg, or a profile that cannot be integrated).
class BridgeError : public RunError {
 public:
  using RunError::RunError;
};

// A state that has blown up (a non-finite or runaway particle): the runner adds which of
// the scene's models came from plugin libraries, whose forces are the first suspects.
class BlowUpError : public RunError {
 public:
  using RunError::RunError;
};

}  // namespace pendular
