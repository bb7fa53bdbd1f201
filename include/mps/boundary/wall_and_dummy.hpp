#pragma once
// Solid boundaries of wall and dummy particles (Koshizuka et al. 1995; Jafari
// Nodoushan et al. 2015, sec. 6-2).
//
// Choices where the paper is silent (documented here):
//  - Number of dummy layers: enough for a wall particle to have full kernel
//    support, ceil(re/l0) - 1, and never fewer than the paper's three.
//  - Every kind takes part in every sum except the artificial viscosity, which
//    acts between fluid particles only so that the numerical damping adds no
//    wall friction (walls are no-slip for the physical viscosity: they carry
//    their own velocity), and the Laplacian of a pressure Poisson equation,
//    which dummy particles do not enter (Koshizuka et al. 1998): wall
//    particles are unknowns of the equation, dummies only complete n.
//  - With a scheme that solves for the wall particles' pressure (semi-implicit
//    MPS), the walls keep that pressure; dummies still take the walls' mean.
//  - Wall particles get their pressure from the equation of state applied to
//    their own number density, p = 0 when they pass the free-surface test, and
//    clamped at zero so that a wall never pulls fluid towards it
//    (Shakibaeinia & Jin 2010).
//  - Dummy particles complete the number density and the Laplacians. They get
//    no pressure from the EOS (their own support is incomplete); instead each
//    takes the mean pressure of the wall particles within re, and with that
//    pressure enters the pressure gradient and p_hat. Without it a fluid
//    particle driven past the wall layer in a violent impact meets no
//    repulsion and leaves through the wall (seen at l0 = 0.04 m in the Zhou case).
//  - Moving walls are advanced kinematically with their prescribed velocity.
//  - Collision guard: a solid neighbour takes no impulse (share 1).
//
// Most solid particles of a tank are far from the water (the walls above it,
// the dummy layers behind them), and walking their neighbour lists every step
// was 30 % of a 3D WC-MPS run. The list holds every pair closer than re + skin
// until it is rebuilt, so a solid particle with no fluid and nothing moving
// in its list, or a dummy whose walls in its list are all such, keeps its n
// and p until then: they are computed on the step the list is new and then
// left as they are (settled_, one byte a particle). The other dummies read
// their walls from a list of them made once per neighbour list (4 bytes a
// particle and 4 for each wall in such a dummy's list). The solid particles'
// n and p are the boundary's alone (the pressure schemes write the fluid's).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "mps/boundary/concept.hpp"
#include "mps/core/error.hpp"
#include "mps/core/parameter.hpp"
#include "mps/neighbors/neighbor_list.hpp"
#include "mps/operators/number_density.hpp"

namespace mps::boundary {

struct WallAndDummy {
  static constexpr std::string_view name = "wall + dummy particles (Koshizuka et al. 1995)";
  static constexpr std::array<Kind, 2> kinds{Kind::Wall, Kind::Dummy};
  static constexpr int min_dummy_layers = 3;  // the paper: "at least three layers"
  using parameters = NoParameters;

  explicit constexpr WallAndDummy(const parameters& = {}) noexcept {}

  /// One wall layer and enough dummy layers for full support of the wall layer.
  template <std::floating_point S>
  [[nodiscard]] static Layers layers(S re, S l0) {
    if (!(l0 > S(0)) || !(re > S(0)) || !std::isfinite(re / l0) || re / l0 > S(100))
      throw InvalidArgument("boundary: need 0 < l0 and 0 < re <= 100 l0 to count wall layers");
    const int support = static_cast<int>(std::ceil(re / l0 - S(1e-9))) - 1;
    return {.wall = 1, .dummy = support > min_dummy_layers ? support : min_dummy_layers};
  }

  [[nodiscard]] static constexpr bool takes_part(Use use, Kind k) noexcept {
    if (use == Use::artificial_viscosity) return k == Kind::Fluid;
    if (use == Use::pressure_poisson) return k != Kind::Dummy;
    return true;
  }

  [[nodiscard]] static constexpr double collision_share(Kind k) noexcept { return k == Kind::Fluid ? 0.5 : 1.0; }

  template <class St>
  void prescribe_motion(St& s) const {
    auto& P = s.particles;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.motion[i] > 0) P.u.col(static_cast<Eigen::Index>(i)) = s.moving_walls[P.motion[i] - 1u].velocity_at(s.time);
  }

  template <class St>
  void advance(St& s, typename St::S dt) const {
    auto& P = s.particles;
    operators::for_each_target(P.size(), [&](std::size_t i) { return P.motion[i] > 0; },
                               [&](std::size_t i) {
                                 const auto c = static_cast<Eigen::Index>(i);
                                 P.x.col(c) += dt * P.u.col(c);
                               });
  }

  template <class St>
  void update_pressure(St& s) const {
    using S = typename St::S;
    auto& P = s.particles;
    const auto c = s.context();
    const S n0 = s.reference.n0;
    const auto& kind = P.kind;
    const auto counted = participants<WallAndDummy, Use::number_density>(kind);
    constexpr bool walls_solved = St::pressure_type::solves(Kind::Wall);
    const bool fresh = new_list(c.list, P.size());
    if (fresh && !walls_solved) {
      const auto& motion = P.motion;
      const auto& list = c.list;
      operators::for_each_target(P.size(), [&](std::size_t i) { return kind[i] == Kind::Wall; }, [&](std::size_t i) {
        settled_[i] = motion[i] == 0 && std::none_of(list[i].begin(), list[i].end(), [&](Index j) {
                        return kind[std::size_t(j)] == Kind::Fluid || motion[std::size_t(j)] > 0;
                      });
      });
      operators::for_each_target(P.size(), [&](std::size_t i) { return kind[i] == Kind::Dummy; }, [&](std::size_t i) {
        settled_[i] = motion[i] == 0 && std::all_of(list[i].begin(), list[i].end(), [&](Index j) {
                        return kind[std::size_t(j)] != Kind::Wall || settled_[std::size_t(j)];
                      });
      });
    }
    const auto live = [&](std::size_t i) { return fresh || !settled_[i]; };
    operators::for_each_target(P.size(), [&](std::size_t i) { return !walls_solved && kind[i] == Kind::Wall && live(i); },
                               [&](std::size_t i) {
      operators::NumberDensitySum<S> ns;
      c.for_each_pair(i, counted, ns);
      const auto k = static_cast<Eigen::Index>(i);
      P.n[k] = ns.sum;
      const S p = s.eos.pressure(ns.sum / n0);
      P.p[k] = s.free_surface.is_surface(ns.sum, n0) ? S(0) : (p > S(0) ? p : S(0));
    });
    const auto is_dummy = [&](std::size_t i) { return kind[i] == Kind::Dummy; };
    const auto unsettled_dummy = [&](std::size_t i) { return kind[i] == Kind::Dummy && !settled_[i]; };
    if (fresh) {
      // The walls in each unsettled dummy's list, in list order: on the steps
      // after this one its pass reads these instead of the whole list (a
      // tenth of it in 3D).
      const auto& list = c.list;
      const auto is_wall = [&](Index j) { return kind[std::size_t(j)] == Kind::Wall; };
      auto& off = dummy_walls_.offset;
      off.assign(P.size() + 1, 0);
      operators::for_each_target(P.size(), unsettled_dummy, [&](std::size_t i) {
        off[i + 1] = static_cast<Index>(std::count_if(list[i].begin(), list[i].end(), is_wall));
      });
      for (std::size_t i = 0; i < P.size(); ++i) off[i + 1] += off[i];
      dummy_walls_.index.resize(std::size_t(off.back()));
      operators::for_each_target(P.size(), unsettled_dummy, [&](std::size_t i) {
        std::copy_if(list[i].begin(), list[i].end(), dummy_walls_.index.begin() + off[i], is_wall);
      });
    }
    const typename St::context_type own_walls{c.x, dummy_walls_, c.w, c.n0, c.lambda};
    const auto walls = [&](std::size_t j) { return kind[j] == Kind::Wall; };
    operators::for_each_target(P.size(), [&](std::size_t i) { return is_dummy(i) && live(i); }, [&](std::size_t i) {
      S sum = 0;
      int count = 0;
      const auto add = [&](Index j, const auto&, S) {
        sum += P.p[j];
        ++count;
      };
      if (fresh)
        c.for_each_within(i, c.w.radius(), walls, add);
      else
        own_walls.for_each_within(i, c.w.radius(), operators::All{}, add);
      const auto k = static_cast<Eigen::Index>(i);
      P.n[k] = 0;
      P.p[k] = count ? sum / S(count) : S(0);
    });
  }

 protected:
  /// Whether `list` is new since settled_ was marked (rebuilt, restored,
  /// never seen, or another list: no two writes of lists share a version,
  /// neighbors::next_version()); if so, settled_ is reset to n zeros for it.
  bool new_list(const neighbors::NeighborList& list, std::size_t n) const {
    if (settled_.size() == n && settled_version_ == list.version) return false;
    settled_.assign(n, 0);
    settled_version_ = list.version;
    return true;
  }

  /// Per particle: 1 if its n and p stay as they are until the list (of
  /// version settled_version_) is rebuilt. A cache over the list, not part
  /// of the component's value.
  mutable std::vector<std::uint8_t> settled_;
  mutable std::uint64_t settled_version_ = 0;

 private:
  /// Each unsettled dummy's walls in the neighbour list of version
  /// settled_version_ (empty rows for every other particle, settled dummies
  /// included: their n and p are not recomputed until the list is new).
  mutable neighbors::NeighborList dummy_walls_;
};

}  // namespace mps::boundary
