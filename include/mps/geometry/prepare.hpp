#pragma once
// What every case description (geometry::DamBreak in 2D, geometry::BoxTank in
// 3D) decides in the solver parameters before it builds its particles: the
// solid layers the model's boundary asks for, the expected maximum speed, the
// sound speed and the region the fluid must stay in.

#include <cmath>
#include <tuple>

#include "mps/boundary/concept.hpp"

namespace mps::geometry {

/// The solid layers the model's boundary asks for at the spacing and
/// effective radius of `p` (a mps::Parameters).
template <class Params>
[[nodiscard]] boundary::Layers layers_for(const Params& p) {
  return Params::model_type::boundary::layers(p.effective_radius(), p.spacing);
}

/// Fills in the case's expected maximum speed (Ritter's front speed of its
/// water), the sound speed c0 = 10 x that speed unless set (Mach <= 0.1;
/// Shakibaeinia & Jin 2010), the fluid region and the walls' top in `p`; builds the particles
/// at p.spacing with the layers of `p`'s boundary, in the hydrostatic state
/// if the case starts from it.
template <class Case, class Params>
[[nodiscard]] auto prepare_case(const Case& c, Params& p) {
  using S = typename Params::S;
  c.validate(p.spacing);
  p.expected_max_speed = c.expected_max_speed(p.gravity.norm());
  if constexpr (requires { p.eos.sound_speed; })
    if (std::isnan(p.eos.sound_speed)) p.eos.sound_speed = 10 * p.expected_max_speed;
  std::tie(p.fluid_lo, p.fluid_hi) = c.fluid_region(p.spacing);
  if constexpr (requires { c.wall_top(p.spacing); }) p.wall_top = c.wall_top(p.spacing);
  auto particles = c.build(p.spacing, layers_for(p));
  if constexpr (requires { p.eos.density; })
    if (c.hydrostatic_start) c.set_hydrostatic(particles, p.spacing, S(p.eos.density) * p.gravity.norm());
  return particles;
}

}  // namespace mps::geometry
