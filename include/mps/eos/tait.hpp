#pragma once
// Tait equation of state in number-density form (Jafari Nodoushan et al. 2015, eq. 20)
// (Monaghan 1994 after Batchelor 1967, as used for WC-MPS by Shakibaeinia & Jin 2010):
//   p = (rho0 c0^2 / gamma) [ (n/n0)^gamma - 1 ]
// with n/n0 = rho/rho0 (Jafari Nodoushan et al. 2015, eq. 6). gamma is a compile-time integer (7 for
// water) so the power is a few multiplications in the hot loop.

#include <cmath>
#include <concepts>
#include <string_view>

#include "mps/eos/concept.hpp"
#include "mps/eos/params.hpp"
#include "mps/core/error.hpp"

namespace mps::eos {

template <int Gamma = 7, std::floating_point S = double>
  requires(Gamma >= 1)
struct Tait {
  using scalar = S;
  using parameters = FluidParameters<S>;
  static constexpr int gamma = Gamma;
  static constexpr std::string_view name = "Tait";

  explicit constexpr Tait(const parameters& p) : Tait(p.density, p.sound_speed) {}

  /// rho0: reference density [kg/m^3]; c0: artificial speed of sound [m/s].
  constexpr Tait(S rho0, S c0) : rho0_(rho0), c0_(c0), k_(rho0 * c0 * c0 / S(Gamma)) {
    if (!(rho0 > S(0)) || !std::isfinite(rho0)) throw InvalidArgument("Tait: density rho0 must be finite and > 0 kg/m^3");
    if (!(c0 > S(0)) || !std::isfinite(c0)) throw InvalidArgument("Tait: sound speed c0 must be finite and > 0 m/s");
  }

  [[nodiscard]] constexpr S density() const noexcept { return rho0_; }
  [[nodiscard]] constexpr S sound_speed() const noexcept { return c0_; }
  /// Pressure constant B = rho0 c0^2 / gamma [Pa] (the paper's "k").
  [[nodiscard]] constexpr S stiffness() const noexcept { return k_; }

  /// p(n/n0) [Pa].
  [[nodiscard]] constexpr S pressure(S ratio) const noexcept { return k_ * (ipow(ratio) - S(1)); }

  /// n/n0 for a pressure p [Pa] (inverse of pressure(); p > -B).
  [[nodiscard]] S ratio(S p) const noexcept { return std::pow(S(1) + p / k_, S(1) / S(Gamma)); }

 private:
  static constexpr S ipow(S x) noexcept {
    S r = 1, b = x;
    for (int e = Gamma; e > 0; e >>= 1) {
      if (e & 1) r *= b;
      b *= b;
    }
    return r;
  }
  S rho0_, c0_, k_;
};

static_assert(eos::EquationOfState<Tait<>>);

}  // namespace mps::eos
