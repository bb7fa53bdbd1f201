#pragma once
// A pressure sensor measured like the experiment: the reading of a face (a
// segment in 2D) is the mean, over points spaced at most l0/2 along it, of the
// fluid pressure interpolated at each point. The interpolation is the
// kernel-weighted, normalised linear fit of the fluid particles within re (a
// moving-least-squares estimate with a linear basis; Belytschko et al. 1996):
//   minimise sum_f w(|x_f - x|) (p_f - a - b.(x_f - x))^2,   p(x) = a,
// which is exact for a linear pressure field even where the support is
// one-sided, as it is on a wall. Where the fit is ill-posed (fewer than D + 1
// fluid particles, or a near-singular moment matrix) it falls back to the
// Shepard mean sum w p / sum w. The estimate is bounded by the smallest and
// largest pressure of the particles within re on both sides of the face: the
// fluid it comes from and the first layer of wall particles behind the face
// (a limiter, as in the slope-limited reconstructions of Barth & Jespersen
// 1989, AIAA 89-0366, which bound a face value by the cells on either side of
// it). So a noisy field near the free surface cannot read below the pressures
// around it (never negative when they are clamped at 0), and a linear field
// stays exact where the pressures around the point span its value. A face
// whose pressure rises towards the wall — still water over a bed, the
// stagnation of an impact — needs the wall side: the fluid alone never spans
// the face's value, and bounded by it the bed of a still tank read the lowest
// fluid row's pressure, l0/2 above the bed (-1 % of rho g H at H = 50 l0).
// The wall particles' pressures only bound the fit; they do not enter it. A
// point whose fluid weight sum w is below dry_fraction n0 is dry and reads 0.
// Samples come from the solver's state, so a sensor reads at the probe
// interval (1 ms for the Zhou case).
//
// A face reads the fluid that presses on it: given the face's normal (towards
// the fluid), the particles behind the face's plane are left out. On a flat
// wall none are; near an edge of an obstacle they are the water flowing over
// the edge on the other side, at a pressure that is not the face's (the box
// of Kleefsman et al. 2005: a sensor 2 cm below the top edge of the front face
// has the layer running over the top within re = 3.1 l0 at l0 = 0.025 m).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mps/core/error.hpp"
#include "mps/core/particles.hpp"
#include "mps/kernels/concept.hpp"
#include "mps/operators/linear_fit.hpp"

namespace mps::probes {

/// Interpolated fluid pressure [Pa] at x from the fluid particles listed in
/// `near` (indices; e.g. those within re of the sensor), 0 if dry. The wall
/// particles listed in `wall` (those behind the sensor's face) widen the
/// limiter's range where they are within re; they do not enter the fit.
template <int D, std::floating_point S, kernels::Kernel K>
[[nodiscard]] S interpolated_pressure(const Particles<D, S>& P, const K& w, const Vec<D, S>& x, S n0,
                                      const std::vector<Index>& near, const std::vector<Index>& wall = {},
                                      S dry_fraction = S(0.05)) {
  operators::LinearFitSum<D, S> fit{.re = w.radius()};
  S sum_wp = 0;
  S p_min = std::numeric_limits<S>::infinity(), p_max = -p_min;
  for (const Index f : near) {
    const Vec<D, S> r = P.x.col(f) - x;
    const S wf = w(r.norm());
    if (wf <= S(0)) continue;
    fit.add(r, wf, P.p[f]);
    sum_wp += wf * P.p[f];
    p_min = std::min(p_min, P.p[f]);
    p_max = std::max(p_max, P.p[f]);
  }
  if (fit.sum_w < dry_fraction * n0) return S(0);
  for (const Index k : wall)
    if (w((P.x.col(k) - x).norm()) > S(0)) p_min = std::min(p_min, P.p[k]), p_max = std::max(p_max, P.p[k]);
  if (const auto c = fit.solve()) return std::clamp(c->value, p_min, p_max);
  return sum_wp / fit.sum_w;
}

/// Mean interpolated fluid pressure [Pa] over the face from a to b (a point
/// sensor when a == b), at points spaced at most l0/2, from the fluid on the
/// side of the face that `normal` points to (any length; the zero vector: all
/// the fluid around, for a point that is on no face), bounded by the
/// pressures of that fluid and of the wall particles behind the face (all of
/// them for the zero vector). The face must lie in the plane normal to
/// `normal`.
template <int D, std::floating_point S, kernels::Kernel K>
[[nodiscard]] S face_pressure(const Particles<D, S>& P, const K& w, const Vec<D, S>& a, const Vec<D, S>& b, S l0, S n0,
                              const Vec<D, S>& normal) {
  const S length = (b - a).norm();
  if (!normal.allFinite() || std::abs(normal.dot(b - a)) > S(1e-6) * normal.norm() * length)
    throw InvalidArgument("pressure sensor: the face's normal must be finite and normal to the face");
  const int points = length > 0 ? static_cast<int>(std::ceil(length / (l0 / 2))) + 1 : 1;
  // The fluid in front of the face and the wall particles behind it, within
  // re of the face's box, once per reading.
  const S re = w.radius();
  const Vec<D, S> lo = a.cwiseMin(b).array() - re, hi = a.cwiseMax(b).array() + re;
  std::vector<Index> near, wall;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == Kind::Dummy) continue;
    const auto xi = P.x.col(static_cast<Eigen::Index>(i));
    if (!(xi.array() >= lo.array()).all() || !(xi.array() <= hi.array()).all()) continue;
    const S side = normal.dot(xi - a);
    if (P.kind[i] == Kind::Fluid && side >= S(0)) near.push_back(static_cast<Index>(i));
    if (P.kind[i] == Kind::Wall && side <= S(0)) wall.push_back(static_cast<Index>(i));
  }
  S sum = 0;
  for (int k = 0; k < points; ++k) {
    const S t = points > 1 ? S(k) / S(points - 1) : S(0);
    sum += interpolated_pressure(P, w, Vec<D, S>(a + t * (b - a)), n0, near, wall);
  }
  return sum / S(points);
}

}  // namespace mps::probes
