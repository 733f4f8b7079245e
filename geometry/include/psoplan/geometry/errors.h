#pragma once
// The library's two exceptions, in the lowest layer so that every layer that throws them
// (validate in the planner layer, the file readers and writers in io) throws the same types.
// (World, make_polygon and make_circle throw std::invalid_argument: see world.h.)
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
