#pragma once
// Free-surface detection by number density (Koshizuka & Oka 1996; Jafari
// Nodoushan et al. 2015, eq. 22): a particle with n* < beta n0 is on the free
// surface and gets p = 0. The paper allows beta in [0.80, 0.99] without saying
// which it used; the default 0.97 is the common MPS choice.

#include <concepts>
#include <string_view>

#include "mps/core/parameter.hpp"
#include "mps/free_surface/concept.hpp"

namespace mps::free_surface {

template <std::floating_point S = double>
struct BetaTest {
  using scalar = S;
  static constexpr std::string_view name = "beta-test (Koshizuka & Oka 1996)";

  struct parameters {
    S beta = S(0.97);  ///< threshold [-], in (0, 1]
    template <class V>
    void describe(V& v) {
      v(Spec{.key = "beta", .flag = "beta", .label = "free-surface threshold (beta)",
             .note = "a particle with n* < beta n0 is on the free surface", .lo = 0, .hi = 1, .lo_open = true},
        beta);
    }
  };

  BetaTest() : BetaTest(parameters{}) {}
  explicit BetaTest(const parameters& p) : beta(p.beta) { validate_fields(p, name); }

  [[nodiscard]] constexpr bool is_surface(S n, S n0) const noexcept { return n < beta * n0; }

  S beta;
};

static_assert(FreeSurfaceTest<BetaTest<>, double>);

}  // namespace mps::free_surface
