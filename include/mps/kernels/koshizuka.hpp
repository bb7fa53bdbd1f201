#pragma once
// Original MPS weight function of Koshizuka & Oka (1996):
//   W(r) = re/r - 1  for 0 < r < re,   0 otherwise.
// Singular at r = 0: a coincident particle pair gives an infinite weight,
// which the solver's finiteness check reports instead of hiding.

#include <concepts>
#include <limits>
#include <string_view>

#include "mps/kernels/concept.hpp"
#include "mps/core/error.hpp"

namespace mps::kernels {

template <std::floating_point S = double>
struct Koshizuka {
  using scalar = S;
  static constexpr std::string_view name = "re/r - 1 (Koshizuka & Oka 1996)";

  explicit constexpr Koshizuka(S effective_radius) : re(effective_radius) {
    if (!(effective_radius > S(0))) throw InvalidArgument("kernel: effective radius re must be > 0 m");
  }

  [[nodiscard]] constexpr S radius() const noexcept { return re; }

  [[nodiscard]] constexpr S operator()(S r) const noexcept {
    if (r >= re) return S(0);
    if (r <= S(0)) return std::numeric_limits<S>::infinity();
    return re / r - S(1);
  }

  /// dW/dr = -re / r^2 for 0 < r < re, 0 beyond (-infinity at r = 0).
  [[nodiscard]] constexpr S derivative(S r) const noexcept {
    if (r >= re) return S(0);
    if (r <= S(0)) return -std::numeric_limits<S>::infinity();
    return -re / (r * r);
  }

  S re;
};

static_assert(kernels::DifferentiableKernel<Koshizuka<>>);

}  // namespace mps::kernels
