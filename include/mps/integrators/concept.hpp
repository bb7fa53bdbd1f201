#pragma once
// The contract of a time integrator.

#include <concepts>
#include <string_view>

#include "mps/core/parameter.hpp"

namespace mps::integrators {

/// A time integrator I for the solver state St:
///  - `name`, `parameters` (described), constructible from them,
///  - `step(s)`: advances the state by one time step of its own choosing
///    (s.dt, s.time and s.step updated).
template <class I, class St>
concept Integrator = requires(const I& i, St& s) {
  { I::name } -> std::convertible_to<std::string_view>;
  requires Described<typename I::parameters>;
  requires std::constructible_from<I, const typename I::parameters&>;
  i.step(s);
};

}  // namespace mps::integrators
