#pragma once
// Cubic MPS weight function of Shakibaeinia & Jin (2010); Jafari Nodoushan et al. 2015, eq. (11):
//   W(r) = (1 - r/re)^3  for 0 <= r < re,   0 otherwise.
// Non-singular (W(0) = 1), which keeps close particle pairs bounded.

#include <concepts>
#include <string_view>

#include "mps/kernels/concept.hpp"
#include "mps/core/error.hpp"

namespace mps::kernels {

template <std::floating_point S = double>
struct Cubic {
  using scalar = S;
  static constexpr std::string_view name = "cubic (Shakibaeinia & Jin 2010)";

  explicit constexpr Cubic(S effective_radius) : re(effective_radius), inv_re(S(1) / effective_radius) {
    if (!(effective_radius > S(0))) throw InvalidArgument("kernel: effective radius re must be > 0 m");
  }

  [[nodiscard]] constexpr S radius() const noexcept { return re; }

  [[nodiscard]] constexpr S operator()(S r) const noexcept {
    if (r >= re) return S(0);
    const S s = S(1) - r * inv_re;
    return s * s * s;
  }

  /// dW/dr = -3 (1 - r/re)^2 / re for r < re, 0 beyond.
  [[nodiscard]] constexpr S derivative(S r) const noexcept {
    if (r >= re) return S(0);
    const S s = S(1) - r * inv_re;
    return S(-3) * s * s * inv_re;
  }

  S re;
  S inv_re;
};

static_assert(kernels::DifferentiableKernel<Cubic<>>);

}  // namespace mps::kernels
