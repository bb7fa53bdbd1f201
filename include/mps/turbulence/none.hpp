#pragma once
// No turbulence model: the viscosity is the molecular one only.

#include <concepts>
#include <cstddef>
#include <string_view>

#include "mps/core/parameter.hpp"
#include "mps/core/vec.hpp"

namespace mps::turbulence {

struct None {
  static constexpr std::string_view name = "none";
  static constexpr bool enabled = false;
  using parameters = NoParameters;

  explicit constexpr None(const parameters& = {}) noexcept {}

  /// Sums nothing.
  struct Term {
    template <class P>
    constexpr void operator()(const P&) const noexcept {}
  };

  template <int D, std::floating_point S>
  [[nodiscard]] constexpr Term pair_term(const VecField<D, S>&, std::size_t) const noexcept {
    return {};
  }
  template <std::floating_point S>
  [[nodiscard]] constexpr S eddy_viscosity(const Term&, S, S) const noexcept {
    return S(0);
  }
};

}  // namespace mps::turbulence
