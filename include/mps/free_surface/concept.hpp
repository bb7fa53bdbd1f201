#pragma once
// The contract of a free-surface detector.

#include <concepts>
#include <string_view>

#include "mps/core/parameter.hpp"

namespace mps::free_surface {

/// Decides from the number density after the prediction whether a particle is
/// on the free surface (and so gets p = 0):
///  - `name`, `parameters` (described), constructible from them,
///  - `is_surface(n, n0)` for a particle of number density n.
template <class F, class S>
concept FreeSurfaceTest = requires(const F& f, S n) {
  { F::name } -> std::convertible_to<std::string_view>;
  requires Described<typename F::parameters>;
  requires std::constructible_from<F, const typename F::parameters&>;
  { f.is_surface(n, n) } -> std::convertible_to<bool>;
};

}  // namespace mps::free_surface
