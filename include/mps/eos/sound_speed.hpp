#pragma once
// Sound-speed and time-step rules of WC-MPS (Shakibaeinia & Jin 2010; Jafari Nodoushan et al. 2015, eq. 20-21).

#include <cmath>
#include <concepts>

#include "mps/core/error.hpp"

namespace mps::eos {

/// c0 = factor * u_max. With factor >= 10 the Mach number stays <= 0.1 and the
/// density variation |d rho|/rho ~ M^2 below 1 % (Shakibaeinia & Jin 2010; Jafari Nodoushan et al. 2015, sec. 5).
template <std::floating_point S>
[[nodiscard]] S sound_speed(S u_max, S factor = S(10)) {
  if (!(u_max > S(0)) || !std::isfinite(u_max)) throw InvalidArgument("sound_speed: u_max must be finite and > 0 m/s");
  if (!(factor > S(0))) throw InvalidArgument("sound_speed: factor must be > 0");
  return factor * u_max;
}

/// CFL step dt = C l0 / c0 (Jafari Nodoushan et al. 2015, eq. 21), C in (0, 1].
template <std::floating_point S>
[[nodiscard]] S cfl_time_step(S courant, S l0, S c0) {
  if (!(courant > S(0) && courant <= S(1))) throw InvalidArgument("cfl_time_step: Courant number C must be in (0, 1]");
  if (!(l0 > S(0))) throw InvalidArgument("cfl_time_step: spacing l0 must be > 0 m");
  if (!(c0 > S(0))) throw InvalidArgument("cfl_time_step: sound speed c0 must be > 0 m/s");
  return courant * l0 / c0;
}

}  // namespace mps::eos
