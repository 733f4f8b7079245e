#pragma once
// The library's two exceptions, in the lowest layer so that every layer (the geometry's World,
// solve / validate, the file readers) throws the same types.
#include <stdexcept>
#include <string>

namespace psoplan {

// Bad user input. what() is the whole one-line message: "<file>: <element>: <fault>" for a
// file, "<element>: <fault>" (e.g. "start: ...") for a value given in memory.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An output file that could not be written.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace psoplan
