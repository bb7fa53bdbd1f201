#pragma once
// One description of a 2D dam break in a rectangular tank, from which every
// case is built: tank, water column against the upstream wall, optional
// still water downstream, optional gate lifted at a constant speed, and the
// layers of solid particles the model's boundary asks for
// (Boundary::layers(re, l0)). x is measured from the inner face of the upstream wall,
// y from the bed.

#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "mps/boundary/concept.hpp"
#include "mps/boundary/moving_wall.hpp"
#include "mps/core/error.hpp"
#include "mps/core/particles.hpp"
#include "mps/geometry/lattice.hpp"
#include "mps/geometry/prepare.hpp"

namespace mps::geometry {

template <std::floating_point S = double>
struct DamBreak {
  S tank_length = 0;       ///< inner length [m]
  S tank_height = 0;       ///< inner height of the walls [m]
  S column_length = 0;     ///< water column length from the upstream wall [m]
  S column_height = 0;     ///< water column height [m]
  S downstream_depth = 0;  ///< still water downstream of the column [m] (0: dry bed)
  S gate_speed = 0;        ///< upward speed of the gate [m/s] (0: no gate, instantaneous release)
  int gate_layers = 2;     ///< thickness of the gate plate in wall layers
  /// The column and the downstream water start at rest in the hydrostatic
  /// state, p = rho0 |g| x depth below their own free surface (false: p = 0).
  /// A scheme that evolves the density takes its initial density from it.
  bool hydrostatic_start = true;

  [[nodiscard]] bool has_gate() const noexcept { return gate_speed > 0; }

  /// The same description in another scalar type (for a single-precision model).
  template <std::floating_point T>
  [[nodiscard]] DamBreak<T> as() const {
    return {.tank_length = T(tank_length), .tank_height = T(tank_height), .column_length = T(column_length),
            .column_height = T(column_height), .downstream_depth = T(downstream_depth), .gate_speed = T(gate_speed),
            .gate_layers = gate_layers, .hydrostatic_start = hydrostatic_start};
  }

  /// Refuses geometry that cannot be built; message names the quantity.
  void validate(S l0) const {
    auto fail = [](const std::string& what) { throw InvalidArgument("dam break: " + what); };
    auto num = [](S v) {
      std::ostringstream s;
      s << v;
      return s.str();
    };
    if (!(l0 > 0)) fail("spacing must be > 0 m");
    if (!(tank_length > 0)) fail("tank length must be > 0 m, got " + num(tank_length));
    if (!(tank_height > 0)) fail("tank height must be > 0 m, got " + num(tank_height));
    if (!(column_length > 0)) fail("column length must be > 0 m, got " + num(column_length));
    if (!(column_height > 0)) fail("column height must be > 0 m, got " + num(column_height));
    if (!(downstream_depth >= 0)) fail("downstream depth must be >= 0 m, got " + num(downstream_depth));
    if (!(gate_speed >= 0)) fail("gate speed must be >= 0 m/s, got " + num(gate_speed));
    if (column_length > tank_length)
      fail("the water column (" + num(column_length) + " m long) does not fit in the tank (" + num(tank_length) + " m)");
    if (column_height > tank_height)
      fail("the water column (" + num(column_height) + " m high) is taller than the tank walls (" + num(tank_height) + " m)");
    if (downstream_depth >= column_height && downstream_depth > 0)
      fail("downstream depth " + num(downstream_depth) + " m must be below the column height " + num(column_height) + " m");
    if (has_gate() && column_length + gate_layers * l0 >= tank_length)
      fail("the gate (" + num(gate_layers * l0) + " m thick) leaves no downstream reach in a tank " + num(tank_length) +
           " m long");
    if (column_length < 2 * l0 || column_height < 2 * l0)
      fail("the water column must be at least 2 particle spacings in each direction (l0 = " + num(l0) + " m)");
  }

  /// sqrt(2 g h0) [m/s], the front speed of Ritter's dry-bed solution, for
  /// gravity of magnitude g [m/s^2].
  [[nodiscard]] S expected_max_speed(S g) const { return std::sqrt(S(2) * g * column_height); }

  /// The solid layers the model's boundary asks for at the spacing and
  /// effective radius of `p` (a mps::Parameters).
  template <class Params>
  [[nodiscard]] static boundary::Layers layers_for(const Params& p) {
    return geometry::layers_for(p);
  }

  /// Fills in what the case decides in the solver parameters `p` and builds
  /// the particles at p.spacing (geometry::prepare_case).
  template <class Params>
  [[nodiscard]] Particles<2, S> prepare(Params& p) const {
    return prepare_case(*this, p);
  }

  /// The free-surface height [m] of the water a fluid particle at x belongs
  /// to on the lattice of spacing l0: the column's or the downstream water's.
  [[nodiscard]] S surface_level(S x, S l0) const {
    auto snap = [&](S v) { return std::round(v / l0) * l0; };
    return x < snap(column_length) ? snap(column_height) : snap(downstream_depth);
  }

  /// p = rho_g x depth for every fluid particle, depth below its own surface
  /// (rho_g = rho0 |g| [Pa/m]).
  void set_hydrostatic(Particles<2, S>& particles, S l0, S rho_g) const {
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (particles.kind[i] != Kind::Fluid) continue;
      const auto c = static_cast<Eigen::Index>(i);
      const S depth = surface_level(particles.x(0, c), l0) - particles.x(1, c);
      particles.p[c] = depth > S(0) ? rho_g * depth : S(0);
    }
  }

  /// Particles on the lattice of spacing l0 with the solid layers a boundary
  /// asks for. Column and downstream water are rounded to whole lattice cells.
  [[nodiscard]] Particles<2, S> build(S l0, boundary::Layers layers) const {
    validate(l0);
    using V = Vec<2, S>;
    auto snap = [&](S v) { return std::round(v / l0) * l0; };
    Particles<2, S> p;
    const S gate_end = snap(column_length) + (has_gate() ? S(gate_layers) * l0 : S(0));
    p.add(fill_box<2, S>(V(0, 0), V(snap(column_length), snap(column_height)), l0), Kind::Fluid);
    if (downstream_depth > 0 && snap(tank_length) > gate_end)
      p.add(fill_box<2, S>(V(gate_end, 0), V(snap(tank_length), snap(downstream_depth)), l0), Kind::Fluid);
    const auto shell = tank<2, S>(V(0, 0), V(snap(tank_length), snap(tank_height)), l0, layers.wall, layers.dummy, true);
    p.add(shell.wall, Kind::Wall);
    p.add(shell.dummy, Kind::Dummy);
    if (has_gate())  // a plate of wall particles as tall as the tank, moving wall 1
      p.add(fill_box<2, S>(V(snap(column_length), 0), V(gate_end, snap(tank_height)), l0), Kind::Wall, 1);
    return p;
  }

  /// The gate's motion: upwards at gate_speed until its lower edge has risen
  /// by the tank height (then it stops, clear of the water).
  [[nodiscard]] std::vector<boundary::MovingWall<2, S>> moving_walls() const {
    if (!has_gate()) return {};
    return {boundary::MovingWall<2, S>{.velocity = Vec<2, S>(0, gate_speed), .start = 0, .stop = tank_height / gate_speed}};
  }

  /// Lattice particles the case will hold (fluid, walls, dummies, gate), for a
  /// memory estimate before anything is allocated.
  [[nodiscard]] double estimated_particles(S l0, boundary::Layers layers) const {
    const double L = tank_length / l0, H = tank_height / l0, K = layers.total();
    double n = (column_length / l0) * (column_height / l0) + (L - column_length / l0) * (downstream_depth / l0);
    n += (L + 2 * K) * (H + K) - L * H;
    if (has_gate()) n += gate_layers * H;
    return n;
  }

  /// The region fluid particles must stay in: up to the centres of the first
  /// wall layer (half a spacing beyond the walls' inner faces, the tank's
  /// length rounded to the lattice as built). A fluid centre beyond that is
  /// inside or behind a wall layer.
  [[nodiscard]] std::pair<Vec<2, S>, Vec<2, S>> fluid_region(S l0) const {
    const S length = std::round(tank_length / l0) * l0;
    return {Vec<2, S>(-l0 / 2, -l0 / 2), Vec<2, S>(length + l0 / 2, std::numeric_limits<S>::infinity())};
  }

  /// The walls' top as built (their height rounded to the lattice).
  [[nodiscard]] S wall_top(S l0) const { return std::round(tank_height / l0) * l0; }
};

}  // namespace mps::geometry
