#pragma once

#include <stdexcept>
#include <string>

namespace tandem {

// Bad input from the user: a malformed scenario, a missing file, a bad flag.
// The command line maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure while a run is under way (a dropped TraCI connection, a SUMO
// error). The command line maps it to exit code 1, after the outputs written
// so far have been flushed.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// No SUMO server to connect to: a RuntimeFailure before anything ran, told
// in one line.
class SumoUnavailable : public RuntimeFailure {
 public:
  using RuntimeFailure::RuntimeFailure;
};

}  // namespace tandem
