#pragma once
// A 3D dam break in a box tank: a rectangular tank open at the top, blocks of
// water at rest, and obstacles (boxes of wall + dummy particles standing in
// the tank), all on one cubic lattice of spacing l0 with the layers of solid
// particles the model's boundary asks for (Boundary::layers(re, l0)).
// x runs along the tank from the inner face of its x = 0 wall, y across it,
// z up from the bed. The 3D counterpart of geometry::DamBreak; the SPHERIC
// Test 2 case (Kleefsman et al. 2005) is one water block and one obstacle.
//
// Every edge is rounded to whole lattice cells (as the 2D column is); an
// obstacle is filled with solid particles to the depth of the solid layers
// below each of its faces that the water can reach (faces on the tank's walls
// or bed are not), wall particles in the first layer(s), dummies behind them,
// nothing deeper. Water cells inside an obstacle are not filled.
//
// An optional gate holds the first water block: a plate of wall particles
// gate_layers spacings thick, across the tank's full width and height, on the
// block's one x face that is not on a tank wall, lifted at gate_speed from
// t = 0 (moving wall 1; the 3D counterpart of DamBreak's gate). Water cells
// of other blocks inside the plate are not filled.

#include <algorithm>
#include <cmath>
#include <optional>
#include <limits>
#include <sstream>
#include <string>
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
struct BoxTank {
  using V = Vec<3, S>;
  /// An axis-aligned box [lo, hi] [m].
  struct Box {
    V lo = V::Zero(), hi = V::Zero();
    template <std::floating_point T>
    [[nodiscard]] typename BoxTank<T>::Box as() const {
      return {lo.template cast<T>(), hi.template cast<T>()};
    }
  };

  S tank_length = 0;  ///< inner length along x [m]
  S tank_width = 0;   ///< inner width along y [m]
  S tank_height = 0;  ///< inner height of the walls [m]
  std::vector<Box> water{};      ///< blocks of water at rest [m]
  std::vector<Box> obstacles{};  ///< solid boxes inside the tank [m]
  /// The water starts in the hydrostatic state, p = rho0 |g| x depth below the
  /// top of its own block (false: p = 0).
  bool hydrostatic_start = true;
  S gate_speed = 0;     ///< upward speed of the gate [m/s] (0: no gate, instantaneous release)
  int gate_layers = 2;  ///< thickness of the gate plate in wall layers

  [[nodiscard]] bool has_gate() const noexcept { return gate_speed > 0; }

  /// The same description in another scalar type.
  template <std::floating_point T>
  [[nodiscard]] BoxTank<T> as() const {
    BoxTank<T> t{.tank_length = T(tank_length), .tank_width = T(tank_width), .tank_height = T(tank_height),
                 .hydrostatic_start = hydrostatic_start, .gate_speed = T(gate_speed), .gate_layers = gate_layers};
    for (const auto& b : water) t.water.push_back(b.template as<T>());
    for (const auto& b : obstacles) t.obstacles.push_back(b.template as<T>());
    return t;
  }

  /// A box with each coordinate rounded to the lattice of spacing l0.
  [[nodiscard]] static Box snapped(const Box& b, S l0) {
    Box s;
    for (int d = 0; d < 3; ++d) {
      s.lo[d] = snap(b.lo[d], l0);
      s.hi[d] = snap(b.hi[d], l0);
    }
    return s;
  }

  /// The tank's inner length, width and height as built (rounded to the lattice) [m].
  [[nodiscard]] V built_size(S l0) const { return V(snap(tank_length, l0), snap(tank_width, l0), snap(tank_height, l0)); }

  /// A length rounded to the lattice of spacing l0.
  [[nodiscard]] static S snap(S v, S l0) { return std::round(v / l0) * l0; }

  /// Refuses geometry that cannot be built; the message names the part.
  void validate(S l0) const {
    auto num = [](S v) {
      std::ostringstream s;
      s << v;
      return s.str();
    };
    auto fail = [](const std::string& what) { throw InvalidArgument("box tank: " + what); };
    auto box_text = [](const Box& b) {
      std::ostringstream s;
      s << "[" << b.lo[0] << ", " << b.hi[0] << "] x [" << b.lo[1] << ", " << b.hi[1] << "] x [" << b.lo[2] << ", "
        << b.hi[2] << "] m";
      return s.str();
    };
    if (!(l0 > 0)) fail("spacing must be > 0 m");
    if (!(tank_length > 0)) fail("tank length must be > 0 m, got " + num(tank_length));
    if (!(tank_width > 0)) fail("tank width must be > 0 m, got " + num(tank_width));
    if (!(tank_height > 0)) fail("tank height must be > 0 m, got " + num(tank_height));
    if (water.empty()) fail("no water block");
    const V inner(tank_length, tank_width, tank_height);
    auto check = [&](const Box& b, const std::string& what) {
      for (int d = 0; d < 3; ++d) {
        if (!std::isfinite(b.lo[d]) || !std::isfinite(b.hi[d])) fail(what + " has a non-finite corner");
        if (!(b.lo[d] >= 0 && b.hi[d] <= inner[d]))
          fail(what + " " + box_text(b) + " is not inside the tank [0, " + num(tank_length) + "] x [0, " +
               num(tank_width) + "] x [0, " + num(tank_height) + "] m");
      }
      const Box s = snapped(b, l0);
      for (int d = 0; d < 3; ++d)
        if (!(s.hi[d] - s.lo[d] >= l0 * S(0.5)))
          fail(what + " " + box_text(b) + " is thinner than one particle spacing (l0 = " + num(l0) + " m) along " +
               std::string(1, "xyz"[d]));
    };
    for (std::size_t k = 0; k < water.size(); ++k) check(water[k], "water block " + std::to_string(k + 1));
    for (std::size_t k = 0; k < obstacles.size(); ++k) check(obstacles[k], "obstacle " + std::to_string(k + 1));
    auto overlap = [&](const Box& a, const Box& b) {
      const Box p = snapped(a, l0), q = snapped(b, l0);
      for (int d = 0; d < 3; ++d)
        if (p.hi[d] <= q.lo[d] + l0 / 4 || q.hi[d] <= p.lo[d] + l0 / 4) return false;
      return true;
    };
    for (std::size_t a = 0; a < water.size(); ++a)
      for (std::size_t b = a + 1; b < water.size(); ++b)
        if (overlap(water[a], water[b]))
          fail("water blocks " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + " overlap");
    for (std::size_t a = 0; a < obstacles.size(); ++a)
      for (std::size_t b = a + 1; b < obstacles.size(); ++b)
        if (overlap(obstacles[a], obstacles[b]))
          fail("obstacles " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + " overlap");
    if (!(gate_speed >= 0) || !std::isfinite(gate_speed))
      fail("gate speed must be a finite number >= 0 m/s, got " + num(gate_speed));
    if (has_gate()) {
      if (gate_layers < 1) fail("the gate must be at least one layer thick, got " + std::to_string(gate_layers));
      const Box s = snapped(water[0], l0);
      const bool lo_open = s.lo[0] > l0 / 4, hi_open = s.hi[0] < snap(tank_length, l0) - l0 / 4;
      if (lo_open == hi_open)
        fail(std::string("the gate holds water block 1 on its one x face inside the tank, but ") +
             (lo_open ? "both its x faces are" : "neither of its x faces is") + " inside the tank");
      const Box g = gate_plate(l0);
      if (g.lo[0] < -l0 / 4 || g.hi[0] > snap(tank_length, l0) + l0 / 4)
        fail("the gate (" + num(gate_layers * l0) + " m thick) does not fit between water block 1 and the tank wall");
      for (std::size_t k = 0; k < obstacles.size(); ++k)
        if (overlap(g, obstacles[k])) fail("the gate overlaps obstacle " + std::to_string(k + 1));
    }
  }

  /// The gate's plate as built [m]: gate_layers spacings thick beside the open
  /// x face of water block 1, across the tank, as tall as its walls.
  [[nodiscard]] Box gate_plate(S l0) const {
    const Box s = snapped(water[0], l0);
    const V top = built_size(l0);
    const S t = S(gate_layers) * l0;
    const bool at_hi = s.hi[0] < top[0] - l0 / 4 && !(s.lo[0] > l0 / 4);
    const S x0 = at_hi ? s.hi[0] : s.lo[0] - t;
    return {V(x0, 0, 0), V(x0 + t, top[1], top[2])};
  }

  /// sqrt(2 g h0) [m/s] for the tallest water block (Ritter's front speed).
  [[nodiscard]] S expected_max_speed(S g) const {
    S h = 0;
    for (const auto& b : water) h = std::max(h, b.hi[2] - b.lo[2]);
    return std::sqrt(S(2) * g * h);
  }

  /// The solid layers the model's boundary asks for (geometry::layers_for).
  template <class Params>
  [[nodiscard]] static boundary::Layers layers_for(const Params& p) {
    return geometry::layers_for(p);
  }

  /// Fills in what the case decides in the solver parameters `p` and builds
  /// the particles at p.spacing (geometry::prepare_case).
  template <class Params>
  [[nodiscard]] Particles<3, S> prepare(Params& p) const {
    return prepare_case(*this, p);
  }

  /// p = rho_g x depth below the top of the fluid particle's own block.
  void set_hydrostatic(Particles<3, S>& particles, S l0, S rho_g) const {
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (particles.kind[i] != Kind::Fluid) continue;
      const auto c = static_cast<Eigen::Index>(i);
      const V x = particles.x.col(c);
      for (const auto& b : water) {
        const Box s = snapped(b, l0);
        if (inside(s, x)) {
          particles.p[c] = rho_g * std::max(S(0), s.hi[2] - x[2]);
          break;
        }
      }
    }
  }

  /// Particles on the lattice of spacing l0: water, the tank's shell, obstacles.
  [[nodiscard]] Particles<3, S> build(S l0, boundary::Layers layers) const {
    validate(l0);
    std::vector<Box> solid;
    for (const auto& o : obstacles) solid.push_back(snapped(o, l0));
    const std::optional<Box> gate = has_gate() ? std::optional<Box>(gate_plate(l0)) : std::nullopt;
    Particles<3, S> p;
    for (std::size_t k = 0; k < water.size(); ++k) {
      const Box s = snapped(water[k], l0);
      auto cells = fill_box<3, S>(s.lo, s.hi, l0);
      std::erase_if(cells, [&](const V& x) {
        return std::any_of(solid.begin(), solid.end(), [&](const Box& o) { return inside(o, x); }) ||
               (k > 0 && gate && inside(*gate, x));
      });
      p.add(cells, Kind::Fluid);
    }
    const V top = built_size(l0);
    const auto shell = tank<3, S>(V::Zero(), top, l0, layers.wall, layers.dummy, true);
    p.add(shell.wall, Kind::Wall);
    p.add(shell.dummy, Kind::Dummy);
    for (const auto& o : solid) {
      const auto [wall, dummy] = obstacle_layers(o, top, l0, layers);
      p.add(wall, Kind::Wall);
      p.add(dummy, Kind::Dummy);
    }
    if (gate) p.add(fill_box<3, S>(gate->lo, gate->hi, l0), Kind::Wall, 1);
    return p;
  }

  /// Lattice particles the case will hold, for a memory estimate before
  /// anything is allocated (obstacles counted full).
  [[nodiscard]] double estimated_particles(S l0, boundary::Layers layers) const {
    const double L = tank_length / l0, W = tank_width / l0, H = tank_height / l0, K = layers.total();
    double n = (L + 2 * K) * (W + 2 * K) * (H + K) - L * W * H;
    for (const auto& b : water) n += double((b.hi - b.lo).prod()) / (double(l0) * l0 * l0);
    for (const auto& b : obstacles) n += double((b.hi - b.lo).prod()) / (double(l0) * l0 * l0);
    if (has_gate()) n += gate_layers * W * H;
    return n;
  }

  /// The region fluid particles must stay in: up to the centres of the first
  /// wall layer of the tank as built (its edges rounded to the lattice; open above).
  [[nodiscard]] std::pair<V, V> fluid_region(S l0) const {
    const V top = built_size(l0);
    return {V::Constant(-l0 / 2), V(top[0] + l0 / 2, top[1] + l0 / 2, std::numeric_limits<S>::infinity())};
  }

  /// The walls' top as built (their height rounded to the lattice).
  [[nodiscard]] S wall_top(S l0) const { return built_size(l0)[2]; }

  /// The gate's motion: upwards at gate_speed until its lower edge has risen
  /// by the tank height (then it stops, clear of the water); none without a gate.
  [[nodiscard]] std::vector<boundary::MovingWall<3, S>> moving_walls() const {
    if (!has_gate()) return {};
    return {boundary::MovingWall<3, S>{.velocity = V(0, 0, gate_speed), .start = 0, .stop = tank_height / gate_speed}};
  }

  /// Whether a lattice centre lies in a (snapped) box.
  [[nodiscard]] static bool inside(const Box& b, const V& x) {
    return (x.array() > b.lo.array()).all() && (x.array() < b.hi.array()).all();
  }

 private:
  /// The solid particles of an obstacle: a cell's layer is its depth in cells
  /// below the nearest face that water can reach (1 = touching it); wall for
  /// layer <= layers.wall, dummy up to layers.total(), none deeper.
  static std::pair<std::vector<V>, std::vector<V>> obstacle_layers(const Box& o, const V& tank_top, S l0,
                                                                   boundary::Layers layers) {
    std::vector<V> wall, dummy;
    const S eps = l0 / 4;
    bool exposed_lo[3], exposed_hi[3];
    for (int d = 0; d < 3; ++d) {
      exposed_lo[d] = o.lo[d] > eps;  // not on the tank's wall or bed
      exposed_hi[d] = d == 2 || o.hi[d] < tank_top[d] - eps;
    }
    for (const V& x : fill_box<3, S>(o.lo, o.hi, l0)) {
      long layer = std::numeric_limits<long>::max();
      for (int d = 0; d < 3; ++d) {
        if (exposed_lo[d]) layer = std::min(layer, std::lround((x[d] - o.lo[d]) / l0 + S(0.5)));
        if (exposed_hi[d]) layer = std::min(layer, std::lround((o.hi[d] - x[d]) / l0 + S(0.5)));
      }
      if (layer <= layers.wall)
        wall.push_back(x);
      else if (layer <= layers.total())
        dummy.push_back(x);
    }
    return {std::move(wall), std::move(dummy)};
  }
};

}  // namespace mps::geometry
