#pragma once
// The parameters every equation of state here takes: the reference density
// and the (artificial) speed of sound.

#include <concepts>
#include <limits>

#include "mps/core/parameter.hpp"

namespace mps::eos {

template <std::floating_point S>
struct FluidParameters {
  S density = S(1000);                                   ///< rho0 [kg/m^3]
  S sound_speed = std::numeric_limits<S>::quiet_NaN();   ///< c0 [m/s]; unset: the case chooses (10 u_max)

  template <class V>
  void describe(V& v) {
    v(Spec{.key = "density_kg_m3", .flag = "density", .label = "density (rho0)", .unit = "kg/m^3", .lo = 0,
           .lo_open = true},
      density);
    v(Spec{.key = "sound_speed_m_s", .flag = "c0", .label = "sound speed (c0)", .unit = "m/s",
           .note = "artificial speed of sound; default: 10 x the case's expected maximum speed (Mach <= 0.1)", .lo = 0,
           .lo_open = true, .may_be_unset = true},
      sound_speed);
  }
};

}  // namespace mps::eos
