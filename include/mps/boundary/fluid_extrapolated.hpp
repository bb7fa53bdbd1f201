#pragma once
// Wall and dummy particles whose pressure is extrapolated from the fluid
// (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057, eq. 27, adapted to MPS):
//
//   p_w = [ sum_f p_f w_wf + rho0 (g - a_w) . sum_f (x_w - x_f) w_wf ] / sum_f w_wf
//
// over the fluid particles f within re of the solid particle w, with the MPS
// weight w_wf in place of the SPH kernel. The second term carries the
// hydrostatic (and wall-acceleration) pressure difference between f and w, so
// the pressure field is continuous across the wall: under still water every
// solid particle reads rho0 g x its own depth, whatever its number density.
// rho0 stands for Adami's rho_f (the fluid's density differs from rho0 by
// less than 1 % at Mach 0.1).
//
// Everything else — layers, which kinds enter which sum, moving walls, the
// collision rule — is WallAndDummy's. Choices where the paper is silent:
//  - Every solid particle, wall or dummy, is extrapolated (Adami's "dummy
//    particles" are all of them); one with no fluid within re reads 0 (it is
//    then outside the support of every fluid particle, or the wall is dry).
//  - The result is clamped at zero, as in WallAndDummy, so that a wall never
//    pulls fluid towards it.
//  - a_w is the moving wall's prescribed acceleration (MovingWall moves at
//    constant velocity: a_w = 0; its impulsive start is not represented).
//  - A solid particle's P.n is the number density that goes with its
//    pressure, n0 EOS^-1(p) (it enters no sum).
//  - With a scheme that solves for the wall particles' pressure (semi-implicit
//    MPS), the walls keep that pressure and only the dummies are extrapolated.
//  - As in WallAndDummy, a solid particle with no fluid in its neighbour
//    list (which holds re + skin until it is rebuilt) reads 0 until the list
//    is rebuilt: it is computed on the step the list is new, then left as it
//    is (walking the many dry particles' lists every step was 11 % of a 3D
//    diffusive run).

#include <algorithm>
#include <string_view>

#include "mps/boundary/wall_and_dummy.hpp"

namespace mps::boundary {

struct FluidExtrapolated : WallAndDummy {
  static constexpr std::string_view name =
      "wall + dummy particles, pressure extrapolated from the fluid (Adami, Hu & Adams 2012)";
  using parameters = NoParameters;

  explicit constexpr FluidExtrapolated(const parameters& = {}) noexcept {}

  template <class St>
  void update_pressure(St& s) const {
    using S = typename St::S;
    constexpr int D = St::D;
    auto& P = s.particles;
    const auto c = s.context();
    const auto& kind = P.kind;
    const S rho0 = s.eos.density(), n0 = s.reference.n0;
    const Vec<D, S> g = s.params.gravity;
    const S n_unloaded = n0 * s.eos.ratio(S(0));  // the many dry solid particles' n, once
    const auto solid = [&](std::size_t i) {
      return kind[i] != Kind::Fluid && !St::pressure_type::solves(kind[i]);
    };
    const auto take = fluid(kind);
    const bool fresh = new_list(c.list, P.size());
    if (fresh) {
      const auto& list = c.list;
      operators::for_each_target(P.size(), solid, [&](std::size_t i) {
        settled_[i] = std::none_of(list[i].begin(), list[i].end(), [&](Index j) { return take(std::size_t(j)); });
      });
    }
    const auto live = [&](std::size_t i) { return solid(i) && (fresh || !settled_[i]); };
    operators::for_each_target(P.size(), live, [&](std::size_t i) {
      const auto k = static_cast<Eigen::Index>(i);
      S sum_w = 0, sum_p = 0;
      Vec<D, S> sum_r = Vec<D, S>::Zero();
      c.for_each_pair(i, take, [&](const auto& pr) {
        sum_w += pr.w;
        sum_p += P.p[pr.j] * pr.w;
        sum_r -= pr.w * pr.r;  // r_wf = x_w - x_f = -(x_f - x_w)
      });
      Vec<D, S> a = Vec<D, S>::Zero();
      if (P.motion[i] > 0) a = s.moving_walls[P.motion[i] - 1u].acceleration_at(s.time);
      S p = sum_w > S(0) ? (sum_p + rho0 * (g - a).dot(sum_r)) / sum_w : S(0);
      if (!(p > S(0))) p = 0;
      P.p[k] = p;
      P.n[k] = p > S(0) ? n0 * s.eos.ratio(p) : n_unloaded;
    });
  }
};

}  // namespace mps::boundary
