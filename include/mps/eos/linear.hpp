#pragma once
// Linear (isothermal) equation of state, the gamma -> 1 limit of Tait:
//   p = rho0 c0^2 (n/n0 - 1)

#include <cmath>
#include <concepts>
#include <string_view>

#include "mps/eos/concept.hpp"
#include "mps/eos/params.hpp"
#include "mps/core/error.hpp"

namespace mps::eos {

template <std::floating_point S = double>
struct Linear {
  using scalar = S;
  using parameters = FluidParameters<S>;
  static constexpr std::string_view name = "linear";

  explicit constexpr Linear(const parameters& p) : Linear(p.density, p.sound_speed) {}

  constexpr Linear(S rho0, S c0) : rho0_(rho0), c0_(c0), k_(rho0 * c0 * c0) {
    if (!(rho0 > S(0)) || !std::isfinite(rho0)) throw InvalidArgument("Linear: density rho0 must be finite and > 0 kg/m^3");
    if (!(c0 > S(0)) || !std::isfinite(c0)) throw InvalidArgument("Linear: sound speed c0 must be finite and > 0 m/s");
  }

  [[nodiscard]] constexpr S density() const noexcept { return rho0_; }
  [[nodiscard]] constexpr S sound_speed() const noexcept { return c0_; }
  [[nodiscard]] constexpr S pressure(S ratio) const noexcept { return k_ * (ratio - S(1)); }
  [[nodiscard]] constexpr S ratio(S p) const noexcept { return S(1) + p / k_; }

 private:
  S rho0_, c0_, k_;
};

static_assert(eos::EquationOfState<Linear<>>);

}  // namespace mps::eos
