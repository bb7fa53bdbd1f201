#pragma once
// Free-surface detection by number density, SPEC eq. (22) (Koshizuka & Oka 1996):
// a particle with n* < beta n0 is on the free surface and gets p = 0.
// The paper allows beta in [0.80, 0.99] without saying which it used; the
// default 0.97 is the common MPS choice.

#include <concepts>
#include <sstream>
#include <string_view>

#include "mps/core/error.hpp"

namespace mps::free_surface {

template <std::floating_point S = double>
struct BetaTest {
  using scalar = S;
  static constexpr std::string_view name = "beta-test (Koshizuka & Oka 1996)";
  static constexpr S default_beta = S(0.97);

  explicit BetaTest(S beta_ = default_beta) : beta(beta_) {
    if (!(beta > S(0) && beta <= S(1))) {
      std::ostringstream m;
      m << "free surface: beta = " << beta << " is outside the allowed range (0, 1]";
      throw InvalidArgument(m.str());
    }
  }

  [[nodiscard]] constexpr bool is_surface(S n, S n0) const noexcept { return n < beta * n0; }

  S beta;
};

}  // namespace mps::free_surface
