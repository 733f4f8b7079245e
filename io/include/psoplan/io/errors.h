#pragma once
#include <stdexcept>
#include <string>

namespace psoplan {

// Bad user input. what() is the whole one-line message: "<file>: <element>: <fault>".
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An output file that could not be written.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace psoplan
