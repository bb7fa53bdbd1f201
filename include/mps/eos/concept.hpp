#pragma once
// The contract of an equation of state in number-density form.

#include <concepts>
#include <string_view>

#include "mps/core/parameter.hpp"

namespace mps::eos {

/// Maps the number-density ratio n/n0 (= rho/rho0) to pressure [Pa] and back:
///  - `scalar`, `name`, and `parameters` (described; density and sound speed),
///  - `pressure(ratio)`  p(n/n0) with p(1) = 0; `ratio(p)` its inverse,
///  - `sound_speed()`    c0 [m/s], `density()` rho0 [kg/m^3],
///  - constructible from its parameters.
template <class E>
concept EquationOfState = requires(const E& e, typename E::scalar x) {
  typename E::scalar;
  requires std::floating_point<typename E::scalar>;
  { E::name } -> std::convertible_to<std::string_view>;
  requires Described<typename E::parameters>;
  { e.pressure(x) } -> std::same_as<typename E::scalar>;
  { e.ratio(x) } -> std::same_as<typename E::scalar>;
  { e.sound_speed() } -> std::same_as<typename E::scalar>;
  { e.density() } -> std::same_as<typename E::scalar>;
  requires std::constructible_from<E, const typename E::parameters&>;
};

}  // namespace mps::eos
