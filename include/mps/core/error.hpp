#pragma once
#include <stdexcept>
#include <string>

namespace mps {

/// Thrown when a parameter or an input is outside its allowed range. The
/// message names the parameter, the value and the range.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Thrown when a running simulation reaches a state it must not continue from
/// (a particle left the domain, a non-finite value, a collapsing time step).
/// The message names the step, the time and the particle id.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown from an observer to end a run early and cleanly (e.g. on SIGINT):
/// the state is complete, so a checkpoint and a last frame can be written.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mps
