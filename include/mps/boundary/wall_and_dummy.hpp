#pragma once
// Solid boundaries of wall and dummy particles (Koshizuka et al. 1995; SPEC sec. 5.2).
//
// Choices where SPEC marks a gap (documented here, settable where it matters):
//  - Number of dummy layers: enough for a wall particle to have full kernel
//    support, ceil(re/l0) - 1, and never fewer than the paper's three.
//  - Wall particles take part in the number density and get their pressure
//    from the equation of state, clamped at zero so that a wall never pulls
//    fluid towards it (Shakibaeinia & Jin 2010).
//  - Dummy particles complete the number density and the viscous Laplacian
//    (they carry the wall's velocity, so the wall is no-slip). They get no
//    pressure from the EOS (their own support is incomplete); instead each
//    takes the mean pressure of the wall particles within re, and with that
//    pressure they enter the pressure gradient and p_hat. Without it a fluid
//    particle that is driven past the wall layer in a violent impact meets no
//    repulsion and leaves through the wall (seen at l0 = 0.04 m in the Zhou
//    case).
//  - Moving walls: each moving group has a prescribed velocity, switched on
//    for start <= t < stop (the lifted gate of the wet-bed case), and its
//    particles are advanced kinematically (SPEC sec. 4.5).

#include <cmath>
#include <limits>
#include <string_view>

#include "mps/core/kind.hpp"
#include "mps/core/vec.hpp"

namespace mps::boundary {

/// A group of wall/dummy particles moving with a prescribed velocity.
template <int D, std::floating_point S = double>
struct MovingWall {
  Vec<D, S> velocity = Vec<D, S>::Zero();            ///< [m/s] while moving
  S start = 0;                                       ///< [s]
  S stop = std::numeric_limits<S>::infinity();       ///< [s]

  [[nodiscard]] Vec<D, S> velocity_at(S t) const {
    return (t >= start && t < stop) ? velocity : Vec<D, S>::Zero();
  }
};

struct WallAndDummy {
  static constexpr std::string_view name = "wall + dummy particles (Koshizuka et al. 1995)";
  static constexpr int min_dummy_layers = 3;  // SPEC sec. 5.2: "at least three layers"

  /// Dummy layers behind one wall layer for an effective radius re.
  template <std::floating_point S>
  [[nodiscard]] static int dummy_layers(S re, S l0) {
    const int support = static_cast<int>(std::ceil(re / l0 - S(1e-9))) - 1;
    return support > min_dummy_layers ? support : min_dummy_layers;
  }

  /// Whether a particle of kind k takes part in the pressure gradient (as
  /// neighbour and in the minimum p_hat).
  [[nodiscard]] static constexpr bool in_pressure_gradient(Kind) noexcept { return true; }

  /// Whether dummy particles take the mean pressure of the wall particles around them.
  static constexpr bool dummy_pressure_from_walls = true;

  /// Whether a particle of kind k gets a pressure from the equation of state.
  [[nodiscard]] static constexpr bool has_pressure(Kind k) noexcept { return k != Kind::Dummy; }

  /// Pressure of a wall particle from its EOS pressure: clamped at zero.
  template <std::floating_point S>
  [[nodiscard]] static constexpr S wall_pressure(S p_eos) noexcept {
    return p_eos > S(0) ? p_eos : S(0);
  }
};

}  // namespace mps::boundary
