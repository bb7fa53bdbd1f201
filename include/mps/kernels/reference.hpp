#pragma once
// Reference quantities of a kernel for a particle lattice of spacing l0:
//  - n0, the number density of a fully supported particle (Koshizuka & Oka 1996; Jafari Nodoushan et al. 2015, eq. 3), and
//  - lambda, the Laplacian correction (Jafari Nodoushan et al. 2015, eq. 10).
// Two ways, both from Koshizuka & Oka (1996):
//  - lattice_reference: discrete sums over the regular lattice (square in 2D,
//    cubic in 3D). This is what the solver uses: with it the gradient of a
//    linear field and the Laplacian of a quadratic field are exact on the lattice.
//  - integral_reference: the continuous forms, n0 = (1/l0^D) * int W dv
//    (Jafari Nodoushan et al. 2015, eq. 4 with N = 1/l0^D) and lambda = int W R^2 dv / int W dv
//    (eq. 10), for comparison.

#include <cmath>
#include <numbers>

#include "mps/kernels/concept.hpp"
#include "mps/core/error.hpp"
#include "mps/core/vec.hpp"

namespace mps::kernels {

template <std::floating_point S>
struct Reference {
  S n0;      ///< number density of a fully supported particle [-]
  S lambda;  ///< Laplacian correction [m^2]
};

/// Calls f(k0, k1, k2) for every point of the D-dimensional regular lattice
/// within m spacings per axis of the origin, the origin left out (k2 = 0 in 2D).
template <int D, class F>
  requires Dimension<D>
void for_each_lattice_point(int m, F&& f) {
  const int kz_lo = (D == 3) ? -m : 0, kz_hi = (D == 3) ? m : 0;
  for (int k2 = kz_lo; k2 <= kz_hi; ++k2)
    for (int k1 = -m; k1 <= m; ++k1)
      for (int k0 = -m; k0 <= m; ++k0)
        if (k0 != 0 || k1 != 0 || k2 != 0) f(k0, k1, k2);
}

/// Discrete n0 and lambda of a fully supported particle of the D-dimensional
/// regular lattice of spacing l0.
template <int D, kernels::Kernel K>
  requires Dimension<D>
[[nodiscard]] Reference<typename K::scalar> lattice_reference(const K& w, typename K::scalar l0) {
  using S = typename K::scalar;
  if (!(l0 > S(0))) throw InvalidArgument("lattice_reference: spacing l0 must be > 0 m");
  S sum_w = 0, sum_wr2 = 0;
  for_each_lattice_point<D>(static_cast<int>(std::ceil(w.radius() / l0)), [&](int k0, int k1, int k2) {
    const S r = l0 * std::sqrt(static_cast<S>(k0 * k0 + k1 * k1 + k2 * k2));
    const S wr = w(r);
    sum_w += wr;
    sum_wr2 += wr * r * r;
  });
  return {sum_w, sum_wr2 / sum_w};
}

/// sum_j w_j over the lattice neighbours of odd parity (k0 + k1 + k2 odd):
/// a field alternating in sign from one lattice point to the next (the
/// checkerboard, wavenumber pi / l0 on every axis) has, under the MPS
/// Laplacian (Koshizuka & Oka 1996, eq. 10), the eigenvalue
/// -2d/(lambda n0) * 2 * this sum, the shortest wave's and, for the cubic
/// kernel at re = 2.1-4 l0, the largest in magnitude of every wavenumber's
/// (to 0.05 %, at re = 2.5 l0 in 3D; checked on a grid of wavenumbers): what
/// bounds an explicit diffusion step.
template <int D, kernels::Kernel K>
  requires Dimension<D>
[[nodiscard]] typename K::scalar lattice_checkerboard_weight(const K& w, typename K::scalar l0) {
  using S = typename K::scalar;
  if (!(l0 > S(0))) throw InvalidArgument("lattice_checkerboard_weight: spacing l0 must be > 0 m");
  S sum = 0;
  for_each_lattice_point<D>(static_cast<int>(std::ceil(w.radius() / l0)), [&](int k0, int k1, int k2) {
    if ((k0 + k1 + k2) % 2 != 0) sum += w(l0 * std::sqrt(static_cast<S>(k0 * k0 + k1 * k1 + k2 * k2)));
  });
  return sum;
}

/// n / n0 of a particle `depth` layers below the outermost layer of the
/// D-dimensional regular lattice of spacing l0 cut by a plane normal to its
/// last axis (depth 0: a particle of the outermost layer; its neighbours are
/// the lattice points at most `depth` layers above it): the number-density
/// deficit that the beta-test sees under a flat free surface. With the cubic
/// kernel at re = 3.1 l0: 0.659 and 0.960 in 2D, 0.704 and 0.969 in 3D for
/// depths 0 and 1, 1 from depth 3 (depth 2 within 2e-5), so the beta-test at
/// beta = 0.97 flags the two outermost layers.
template <int D, kernels::Kernel K>
  requires Dimension<D>
[[nodiscard]] typename K::scalar lattice_layer_ratio(const K& w, typename K::scalar l0, int depth) {
  using S = typename K::scalar;
  if (!(l0 > S(0))) throw InvalidArgument("lattice_layer_ratio: spacing l0 must be > 0 m");
  if (depth < 0) throw InvalidArgument("lattice_layer_ratio: depth must be >= 0 layers");
  S all = 0, kept = 0;
  for_each_lattice_point<D>(static_cast<int>(std::ceil(w.radius() / l0)), [&](int k0, int k1, int k2) {
    const S wr = w(l0 * std::sqrt(static_cast<S>(k0 * k0 + k1 * k1 + k2 * k2)));
    all += wr;
    if ((D == 3 ? k2 : k1) <= depth) kept += wr;
  });
  return kept / all;
}

namespace detail {

/// Radial integral int_0^re f(r) (surface of the unit D-sphere) r^(D-1) dr by
/// composite 8-point Gauss-Legendre (exact for the polynomial kernels here;
/// the nodes are never at r = 0, so re/r - 1 is integrable too).
template <int D, std::floating_point S, class F>
S radial_integral(S re, F f) {
  constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  constexpr double wt[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  constexpr int panels = 64;
  const S h = re / panels;
  S sum = 0;
  for (int p = 0; p < panels; ++p) {
    const S mid = (S(p) + S(0.5)) * h;
    for (int q = 0; q < 4; ++q)
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        const S r = mid + S(sgn) * S(x[q]) * h / 2;
        sum += S(wt[q]) * (h / 2) * f(r) * (D == 2 ? r : r * r);
      }
  }
  const S surface = (D == 2) ? S(2) * std::numbers::pi_v<S> : S(4) * std::numbers::pi_v<S>;
  return surface * sum;
}

}  // namespace detail

/// Continuous n0 and lambda (Jafari Nodoushan et al. 2015, eq. 4 and 10) for a lattice of spacing l0.
template <int D, kernels::Kernel K>
  requires Dimension<D>
[[nodiscard]] Reference<typename K::scalar> integral_reference(const K& w, typename K::scalar l0) {
  using S = typename K::scalar;
  if (!(l0 > S(0))) throw InvalidArgument("integral_reference: spacing l0 must be > 0 m");
  const S iw = detail::radial_integral<D>(w.radius(), [&](S r) { return w(r); });
  const S iwr2 = detail::radial_integral<D>(w.radius(), [&](S r) { return w(r) * r * r; });
  return {iw / std::pow(l0, S(D)), iwr2 / iw};
}

}  // namespace mps::kernels
