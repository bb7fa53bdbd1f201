#pragma once
// The contract of a turbulence closure.

#include <concepts>
#include <string_view>

#include "mps/core/parameter.hpp"
#include "mps/core/vec.hpp"
#include "mps/operators/context.hpp"

namespace mps::turbulence {

/// Adds an eddy viscosity to the molecular one:
///  - `name`, `enabled` (false: the integrator skips it), `parameters`
///    (described), constructible from them,
///  - `eddy_viscosity(ctx, u, l0, targets, take, nu_t)`: nu_t [m^2/s] of every
///    particle `targets` admits (0 for the others), from the velocity u over
///    the neighbours `take` admits, on the operator context `Ctx`.
template <class T, class Ctx>
concept TurbulenceModel = requires(const T& t, const Ctx& c, const VecField<Ctx::dimension, typename Ctx::scalar>& u,
                                   typename Ctx::scalar l0, ScalarField<typename Ctx::scalar>& nu_t) {
  { T::name } -> std::convertible_to<std::string_view>;
  { T::enabled } -> std::convertible_to<bool>;
  requires Described<typename T::parameters>;
  requires std::constructible_from<T, const typename T::parameters&>;
  t.eddy_viscosity(c, u, l0, operators::All{}, operators::All{}, nu_t);
};

}  // namespace mps::turbulence
