#pragma once
// The contract of a turbulence closure.

#include <concepts>
#include <cstddef>
#include <string_view>

#include "mps/core/parameter.hpp"
#include "mps/core/vec.hpp"
#include "mps/operators/context.hpp"

namespace mps::turbulence {

/// Adds an eddy viscosity to the molecular one, particle by particle, from a
/// sum over the neighbours (so that the integrator folds it into the pass
/// that also sums the viscous Laplacian over the same pairs):
///  - `name`, `enabled` (false: the integrator skips it), `parameters`
///    (described), constructible from them,
///  - `pair_term(u, i)`: a pair term (called with each operators::Pair of i,
///    over the neighbours the boundary admits for the velocity gradient) for
///    the velocity field u [m/s],
///  - `eddy_viscosity(term, n0, l0)`: nu_t,i [m^2/s] from the summed term, the
///    reference number density n0 and the particle spacing l0 [m].
template <class T, class Ctx>
concept TurbulenceModel =
    requires(const T& t, const VecField<Ctx::dimension, typename Ctx::scalar>& u, std::size_t i,
             const typename Ctx::pair_type& p, typename Ctx::scalar n0, typename Ctx::scalar l0) {
      { T::name } -> std::convertible_to<std::string_view>;
      { T::enabled } -> std::convertible_to<bool>;
      requires Described<typename T::parameters>;
      requires std::constructible_from<T, const typename T::parameters&>;
      requires requires(decltype(t.pair_term(u, i)) term) {
        term(p);
        { t.eddy_viscosity(term, n0, l0) } -> std::convertible_to<typename Ctx::scalar>;
      };
    };

}  // namespace mps::turbulence
