#pragma once
// A group of solid particles moving with a prescribed velocity, switched on
// for start <= t < stop (the lifted gate of the wet-bed case; Jafari Nodoushan
// et al. 2015, sec. 7-1). Particles follow group k when their `motion` is k + 1.

#include <concepts>
#include <limits>

#include "mps/core/vec.hpp"

namespace mps::boundary {

template <int D, std::floating_point S = double>
struct MovingWall {
  Vec<D, S> velocity = Vec<D, S>::Zero();       ///< [m/s] while moving
  S start = 0;                                  ///< [s]
  S stop = std::numeric_limits<S>::infinity();  ///< [s]

  [[nodiscard]] Vec<D, S> velocity_at(S t) const { return (t >= start && t < stop) ? velocity : Vec<D, S>::Zero(); }
  /// The prescribed acceleration [m/s^2]: zero, the velocity is constant
  /// while the wall moves (the impulsive start and stop are not represented).
  [[nodiscard]] Vec<D, S> acceleration_at(S) const { return Vec<D, S>::Zero(); }
};

}  // namespace mps::boundary
