#pragma once
// Run parameters of a WC-MPS simulation, SI units throughout. Validated once,
// when the solver is built (Solver's constructor), with messages that name the
// parameter, its value and the allowed range.

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "mps/core/error.hpp"
#include "mps/core/vec.hpp"

namespace mps::solver {

template <int D, std::floating_point S = double>
struct Parameters {
  static constexpr S unset = std::numeric_limits<S>::quiet_NaN();

  S spacing = unset;           ///< l0, initial particle spacing [m]
  S re_over_l0 = S(3.1);       ///< effective radius re / l0 (SPEC gives none; 3.1 keeps >= 3 dummy layers)
  S density = S(1000);         ///< rho0 [kg/m^3]
  S sound_speed = unset;       ///< c0, artificial speed of sound [m/s]
  S expected_max_speed = 0;    ///< u_max expected [m/s]; c0 < 10 u_max gives a warning (0: no check)
  S courant = S(0.2);          ///< C in dt = C l0 / c0 (SPEC eq. 21), in (0, 1]
  S beta = S(0.97);            ///< free-surface threshold, n* < beta n0 (SPEC eq. 22), in (0, 1]
  S viscosity = S(1e-6);       ///< molecular kinematic viscosity [m^2/s] (water at 20 C)
  S smagorinsky = S(0.12);     ///< Cs of the SPS model (used when the model has turbulence)
  /// Artificial viscosity alpha: adds nu_art = alpha c0 l0 / (2 (D + 2)) to the
  /// viscosity, the continuum limit of Monaghan's artificial viscosity
  /// (Monaghan 2005, Rep. Prog. Phys. 68). SPEC gives no damping; without it the
  /// particle noise of WC-MPS grows without bound in still water (measured:
  /// mean speed 0.09 m/s after 1 s in a 0.5 m tank at l0 = 0.02 m). nu_art -> 0
  /// as l0 -> 0. 0 switches it off.
  S artificial_viscosity = S(0.1);
  Vec<D, S> gravity = default_gravity();  ///< [m/s^2]; the last axis is vertical
  Vec<D, S> domain_lo = Vec<D, S>::Constant(unset);  ///< box the particles must stay in [m]
  Vec<D, S> domain_hi = Vec<D, S>::Constant(unset);  ///< (unset: particles' bounding box + its height above)
  /// Collision guard (Koshizuka et al. 1998; Lee et al. 2011): a fluid particle
  /// approaching another particle closer than collision_over_l0 * l0 loses the
  /// approaching part of the relative normal velocity, with restitution
  /// coefficient `restitution`. Rarely active in the bulk (|r| ~ l0); it keeps a
  /// fast particle from squeezing between the wall particles of one layer in a
  /// violent impact. 0 switches it off.
  S collision_over_l0 = S(0.6);
  S restitution = S(0.2);      ///< [0, 1]
  Vec<D, S> fluid_lo = Vec<D, S>::Constant(-std::numeric_limits<S>::infinity());  ///< box fluid must stay in [m]
  Vec<D, S> fluid_hi = Vec<D, S>::Constant(std::numeric_limits<S>::infinity());   ///< (the faces of the walls)
  S skin_over_l0 = S(0.4);     ///< Verlet skin of the neighbour list / l0 (0: rebuild every use)
  int reorder_every = 200;     ///< reorder particles by cell every this many list rebuilds (0: never)
  bool clamp_negative_pressure = true;  ///< fluid p < 0 set to 0 (tensile-instability guard)
  S viscous_number = S(0.125); ///< dt <= viscous_number l0^2 / nu_max
  S min_dt_fraction = S(1e-6); ///< stop if dt < this x the CFL step C l0 / c0

  static Vec<D, S> default_gravity() {
    Vec<D, S> g = Vec<D, S>::Zero();
    g[D - 1] = S(-9.81);
    return g;
  }

  [[nodiscard]] S effective_radius() const { return re_over_l0 * spacing; }

  /// The artificial kinematic viscosity alpha c0 l0 / (2 (D + 2)) [m^2/s].
  [[nodiscard]] S artificial_kinematic_viscosity() const {
    return artificial_viscosity * sound_speed * spacing / S(2 * (D + 2));
  }

  /// Throws InvalidArgument for the first parameter out of range; returns
  /// warnings (each one line) for values that are allowed but suspicious.
  std::vector<std::string> validate() const {
    std::vector<std::string> warnings;
    auto fail = [](const char* name, S value, const char* range) {
      std::ostringstream m;
      m << "parameter " << name << " = " << value << " is outside the allowed range " << range;
      throw InvalidArgument(m.str());
    };
    if (!(spacing > 0) || !std::isfinite(spacing)) fail("spacing (l0) [m]", spacing, "(0, inf)");
    if (!(re_over_l0 > 1) || !std::isfinite(re_over_l0)) fail("re/l0", re_over_l0, "(1, inf): re must exceed l0");
    if (!(density > 0) || !std::isfinite(density)) fail("density (rho0) [kg/m^3]", density, "(0, inf)");
    if (!(sound_speed > 0) || !std::isfinite(sound_speed)) fail("sound speed (c0) [m/s]", sound_speed, "(0, inf)");
    if (!(courant > 0 && courant <= 1)) fail("Courant number (C)", courant, "(0, 1]");
    if (!(beta > 0 && beta <= 1)) fail("free-surface threshold (beta)", beta, "(0, 1]");
    if (!(viscosity >= 0) || !std::isfinite(viscosity)) fail("viscosity (nu) [m^2/s]", viscosity, "[0, inf)");
    if (!(smagorinsky >= 0 && smagorinsky <= 1)) fail("Smagorinsky constant (Cs)", smagorinsky, "[0, 1]");
    if (!(artificial_viscosity >= 0 && artificial_viscosity <= 1))
      fail("artificial viscosity (alpha)", artificial_viscosity, "[0, 1]");
    if (!(collision_over_l0 >= 0 && collision_over_l0 < 1)) fail("collision distance / l0", collision_over_l0, "[0, 1)");
    if (!(restitution >= 0 && restitution <= 1)) fail("restitution coefficient", restitution, "[0, 1]");
    if (!(skin_over_l0 >= 0 && skin_over_l0 <= 2)) fail("skin/l0", skin_over_l0, "[0, 2]");
    if (reorder_every < 0) fail("reorder_every", S(reorder_every), "[0, inf)");
    if (!(viscous_number > 0 && viscous_number <= S(0.5))) fail("viscous number", viscous_number, "(0, 0.5]");
    if (!(min_dt_fraction > 0 && min_dt_fraction < 1)) fail("min dt fraction", min_dt_fraction, "(0, 1)");
    for (int d = 0; d < D; ++d)
      if (!std::isfinite(gravity[d])) fail("gravity [m/s^2]", gravity[d], "finite values");
    if (!(expected_max_speed >= 0) || !std::isfinite(expected_max_speed))
      fail("expected maximum speed [m/s]", expected_max_speed, "[0, inf)");
    if (expected_max_speed > 0 && sound_speed < 10 * expected_max_speed) {
      std::ostringstream m;
      m << "warning: sound speed c0 = " << sound_speed << " m/s is below 10 x the expected maximum velocity "
        << expected_max_speed << " m/s (= " << 10 * expected_max_speed
        << " m/s); density errors may exceed 1 % (SPEC sec. 4.3.2)";
      warnings.push_back(m.str());
    }
    if (courant > S(0.5)) {
      std::ostringstream m;
      m << "warning: Courant number C = " << courant << " is above 0.5, the largest value the paper found stable";
      warnings.push_back(m.str());
    }
    return warnings;
  }
};

}  // namespace mps::solver
