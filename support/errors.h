// Bad input from the user: the front end prints the message on one line and exits with
// code 2, before any work starts. Thrown by every layer that checks what the user gave.
#pragma once

#include <stdexcept>

namespace solverlab {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace solverlab
