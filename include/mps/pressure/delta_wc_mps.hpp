#pragma once
// A diffusive weakly compressible MPS scheme: the number density is state,
// evolved by the continuity equation, with a density-diffusion term in the
// spirit of delta-SPH (Molteni & Colagrossi 2009, Comput. Phys. Commun.
// 180:861, eq. 11; Antuono et al. 2010, Comput. Phys. Commun. 181:532) written
// with the MPS Laplacian and made hydrostatically consistent (Antuono et al.
// 2012, Comput. Phys. Commun. 183:2570, the hydrostatic part of the density
// taken out of the diffused difference). In every step, at the predicted
// positions x* and velocities u*:
//
//   dn_i/dt = sum_j w'(r_ij) (u_j - u_i).r_ij / r_ij + D_i  (continuity: the time derivative of n_i = sum_j w(r_ij))
//   D_i     = delta h c0 kappa 2d/(lambda n0) sum_j [p_j - p_i - rho0 g.(x_j - x_i)] w_ij
//   n_i    <- n_i + dt dn_i/dt,  p_i = EOS(n_i / n0)
//
// with r_ij = x_j - x_i and w' = dw/dr. The first sum is the exact rate of
// change of the number density of Koshizuka & Oka (1996, eq. 4) along the
// particle paths, the MPS counterpart of the SPH continuity equation
// d rho_i/dt = sum_j m_j (u_i - u_j).grad W_ij (Monaghan 1992, Annu. Rev.
// Astron. Astrophys. 30:543, eq. 3.3), which is likewise the time derivative
// of the density summation: the evolved n changes exactly as the particle
// arrangement does, and keeps its own level (no deficiency at the free
// surface). exact_rate = false uses -n_i <div u*>_i with the MPS divergence
// (Koshizuka & Oka 1996, eq. 8) instead, which is not that derivative: a
// particle sliding at speed U one l0 from a wall of particles reads from the
// wall pairs a spurious +-0.0067 U/l0 (cubic weight, re = 3.1 l0), a
// number-density swing of ~0.2 % per lattice spacing passed (~0.4 rho g H on
// the Zhou wall at c0 = 34 m/s), and random particle motion likewise
// leaves pressure noise. Measured on the Zhou sensor P1 (face sensor, noise
// as the validation report defines it, t* in [3.2, 5]): 0.076 against 0.23
// rho g H at l0 = 0.015 m, 0.056 against 0.19 at l0 = 0.01 m (both delta = 0.1).
//
// where p_j = EOS(n_j / n0) is the pressure of the evolved number density
// (unclamped), kappa = n0 / (rho0 c0^2) converts a pressure difference into a
// number-density difference (the equation of state's slope at n0; exact for
// the linear EOS, within ~3 % for Tait at a 0.5 m depth), and h = re / 2, the
// smoothing length of an SPH kernel with the same support. The sum is the MPS
// Laplacian (Koshizuka & Oka 1996, eq. 10) of the non-hydrostatic pressure,
// so D_i ~ delta h c0 lap(n - n_hydrostatic), the delta-SPH term's continuum
// limit.
//
// delta = 1.5, above the 0.1 usual in delta-SPH: the diffusion is what damps
// the pressure noise left at the wall, an acoustic oscillation of the water
// against it (at l0 = 0.005 m mostly 50-100 Hz, a frequency that scales with
// c0), which a diffusion of strength delta h c0 damps less as h falls.
// Measured with the exact rate on one build (Zhou P1 face noise / rho g H at
// l0 = 0.01 and 0.005 m; Martin & Moyce n^2 = 2 at a/40, Z / H error;
// still-water bed-pressure std / rho g H at l0 = 0.01 m; Zhou H2 RMS error
// to 1.3 s at 0.01 m):
//   delta = 0.5: 0.028, 0.040; 10.3 % / 1.5 %; 0.29 %; 0.032 m
//   delta = 1.0: 0.027, 0.014; 10.3 % / 1.6 %; 0.09 %; 0.033 m
//   delta = 1.5: 0.018, 0.013; 10.0 % / 1.6 %; 0.05 %; 0.033 m
//   delta = 2.0: 0.018, -;     9.5 % / 1.5 %; 0.03 %; 0.034 m
// (delta = 0.1 and 0.3 on an earlier build: noise 0.056 and 0.035 at 0.01 m,
// still water 0.9 % and 0.5 %.) The noise stops falling above 1.5 while the
// explicit diffusion's stable step shrinks towards the sound speed's:
// max_time_step() bounds the step (delta C re / l0 <= 1.46 in 2D, 1.39 in 3D
// for the cubic kernel at re = 3.1 l0; 0.93 with the defaults).
//
// Properties (tested):
//  - On water at rest in the hydrostatic state p_j - p_i = rho0 g.(x_j - x_i)
//    for every pair, so D_i = 0 to round-off: still water is not diffused.
//  - The pair term is antisymmetric in i, j with a symmetric weight, and only
//    fluid pairs enter it, so sum_i D_i = 0: the diffusion conserves the total
//    fluid number density sum_i n_i (the discrete mass, n_i / n0 = rho_i / rho0).
//  - The exact rate is the derivative of the sum along the particle paths;
//    with shift_in_rate, along the shifted paths, and after a shifting step
//    the evolved n is the recount to second order in the shift.
//
// The rate runs over the neighbours the boundary admits for the continuity
// equation (fluid, wall and dummy particles for WallAndDummy: a fluid
// particle approaching a wall is compressed by it). exact_rate needs the
// kernel's slope (kernels::DifferentiableKernel). The free surface is
// found as in WC-MPS, by the beta-test on the number density recounted at x*
// (Jafari Nodoushan et al. 2015, eq. 22), and gets p = 0 with the number
// density that goes with it, n = n0: with the divergence form the rate of a
// particle with half a neighbourhood is biased, and its evolved n would drift
// (measured: +3 % in 1 s of still water), then kick the particle when it
// rejoins the bulk. With surface_extrapolation the flagged particles take
// instead the interior's pressure extrapolated to p = 0 at the surface, half
// a spacing beyond the outermost particles (extrapolate_surface(); off by
// default). (surface_test = false: p from the evolved n everywhere, as
// in delta-SPH; measured noisier with the divergence form: Zhou P1 noise 0.58
// against 0.28 rho g H at l0 = 0.02 m; not measured with the exact rate.)
// Negative fluid pressures are clamped to zero unless keep_negative_pressure,
// as in pressure::WcMps. The initial number density follows the particles'
// initial pressure (n = n0 EOS^-1(p)): a case that starts in the hydrostatic
// state (geometry::DamBreak::hydrostatic_start) starts at rest.
//
// The scheme needs less artificial viscosity than WC-MPS (the diffusion
// carries the stabilisation); it recommends to the integrator alpha = 0.02,
// the corrected pressure gradient and particle shifting. Without a recount
// nothing ties the pressure to the particle arrangement, so the gradient's
// error on a disordered arrangement drives a slow circulation in still water
// (the scheme's first version, 2026-12-14, delta = 0.1 and the divergence
// form, at l0 = 0.02 m: mean speed 0.03 m/s after 2 s, 0.007 m/s with the
// corrected gradient, which removes that error for the hydrostatic field, and
// shifting, which keeps the arrangement regular). With today's defaults it
// is the wall pressure in a violent flow that needs the shifting (one run
// each, 2026-12-22, without -> with A = 0.01): Zhou at l0 = 0.01 m, P1 noise
// 0.036 -> 0.018 rho g H (face sensor), H1 / H2 RMS error 0.021 / 0.032 ->
// 0.024 / 0.033 m; Martin & Moyce at a/40, Z / H error 10.6 / 1.2 -> 10.0 /
// 1.6 %; still water at l0 = 0.02 m, bed std over t in [2, 3] s 1.7 -> 0.7 %
// rho g H, mean speed at 3 s 0.010 m/s either way. Shifting coefficient
// A = 0.01: at A = 0.02 the Zhou dam break at l0 = 0.015 m ejected a splash
// particle from the domain with c0 = 25 and 35 m/s; at 0.01 and 0.005 it ran
// through, and still water at l0 = 0.01 m is as quiet (std 0.6 % rho g H).
//
// The shift moves particle i by dr_i on top of dt u_i, and the rate above,
// a sum over the velocities, does not see it: the evolved n drifts from the
// arrangement. In a draining 3D reservoir (Kleefsman et al. 2005 at l0 =
// 0.025 m) the particles whose support is full pack to a recounted 1.027 /
// 1.085 n0 at 1 / 1.5 s while their evolved n reads 1.002 / 1.001 n0, and
// the water there stands low. shift_in_rate adds dr_j / dt to every fluid
// particle's velocity in the rate, so that the rate is the derivative of
// the sum along the shifted paths (walls do not shift): the recount then
// reads 0.997 / 0.992 n0, and H4's RMS error over t in [0.8, 2.5] s falls
// from 0.024 to 0.012 m (WC-MPS: 0.008 m). It is off by default, because
// the shift's fluctuation from step to step then reaches the pressure:
// Zhou at l0 = 0.01 m, P1 face noise 0.018 -> 0.044 rho g H (0.040 with
// A = 0.005; the target is 0.03), the Martin & Moyce front at a/40
// 9.9 -> 10.5 %; still water as quiet (bed std 0.1 % rho g H at 0.01 m).
// (Measured 2026-12-24, one run each; the README's Kleefsman section has
// the rest.) The packing starts at the surface: the outermost layers, at
// p = 0, pack with or without shifting (the second recounts 1.05 n0 at 1 s
// at l0 = 0.05 m, the lattice's 0.97 n0), and the shift then carries that
// crowding down through the reservoir. A shift that is tangential near the
// surface (integrators::FractionalStep::parameters::shifting_tangential,
// off by default) stops it there without reaching the rate: the reservoir
// below recounts 0.98-0.99 n0, H4 over [0.8, 2.5] s reads 0.023 m against
// 0.036 m at l0 = 0.05 m, and the Zhou P1 face noise at l0 = 0.01 m is
// 0.021 against 0.018 rho g H (measured 2026-12-25, one run each).

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

#include "mps/boundary/concept.hpp"
#include "mps/core/error.hpp"
#include "mps/core/parameter.hpp"
#include "mps/kernels/concept.hpp"
#include "mps/kernels/reference.hpp"
#include "mps/operators/gradient.hpp"
#include "mps/operators/laplacian.hpp"
#include "mps/operators/linear_fit.hpp"
#include "mps/pressure/concept.hpp"

namespace mps::pressure {

/// Pair term of the diffusion sum at particle i: sum += [p_j - p_i - rho0 g.r_ij] w_ij
/// (the hydrostatic part left in when `correct` is false), p_j = pressure_of(j),
/// the pressure of j's evolved n.
template <class PressureOf, int D, std::floating_point S>
struct DiffusionSum {
  PressureOf pressure_of;
  S p_i;
  Vec<D, S> rho_g;
  bool correct;
  S sum = 0;
  template <class Pr>
  void operator()(const Pr& pr) {
    S dp = pressure_of(pr.j) - p_i;
    if (correct) dp -= rho_g.dot(pr.r);
    sum += dp * pr.w;
  }
};
template <class PressureOf, int D, std::floating_point S>
DiffusionSum(PressureOf, S, Vec<D, S>, bool) -> DiffusionSum<PressureOf, D, S>;

struct DeltaWcMps {
  static constexpr std::string_view name =
      "diffusive WC-MPS: continuity equation + hydrostatic-consistent density diffusion "
      "(after Molteni & Colagrossi 2009, Antuono et al. 2010)";
  /// The artificial viscosity this scheme recommends to the integrator.
  static constexpr double recommended_artificial_viscosity = 0.02;
  /// The particle shifting coefficient it recommends (integrators::FractionalStep::parameters::shifting).
  static constexpr double recommended_shifting = 0.01;

  struct parameters {
    double delta = 1.5;                   ///< diffusion coefficient delta [-]
    bool hydrostatic_correction = true;   ///< take the hydrostatic part out of the diffused pressure
    bool keep_negative_pressure = false;  ///< false: fluid p < 0 is set to 0
    bool surface_test = true;             ///< beta-test surface particles get p = 0 and n = n0
    bool exact_rate = true;               ///< continuity: dn/dt = d/dt sum_j w(r_ij); false: -n div u
    bool shift_in_rate = false;           ///< the continuity rate follows the shifted motion too
    /// Surface particles get the interior's pressure extrapolated to p = 0 at
    /// the surface, not p = 0 at their own centres (see extrapolate_surface()).
    bool surface_extrapolation = false;
    template <class V>
    void describe(V& v) {
      v(Spec{.key = "surface_test", .flag = "surface-test",
             .label = "free-surface particles (beta-test on the recounted n) get p = 0 and n = n0",
             .note = "false: p from the evolved n everywhere"},
        surface_test);
      v(Spec{.key = "surface_extrapolation", .flag = "surface-extrapolation",
             .label = "free-surface particles get the interior's pressure gradient extrapolated to p = 0 at the "
                      "surface, (0.5 + k) l0 beyond a particle k layers deep",
             .note = "false: p = 0 at the surface particles' centres (Koshizuka & Oka 1996)"},
        surface_extrapolation);
      v(Spec{.key = "exact_rate", .flag = "exact-rate",
             .label = "continuity equation as the time derivative of the number density sum",
             .note = "false: -n times the MPS divergence (Koshizuka & Oka 1996)"},
        exact_rate);
      v(Spec{.key = "shift_in_rate", .flag = "shift-in-rate",
             .label = "the continuity rate sees the particle shifting's displacement as a velocity",
             .note = "false: the rate sums the fluid velocities only"},
        shift_in_rate);
      v(Spec{.key = "delta", .flag = "delta", .label = "density diffusion coefficient (delta)",
             .note = "D = delta h c0 lap(n), h = re/2; 0 switches the diffusion off; the step is kept within the "
                     "explicit diffusion's stable one",
             .lo = 0, .hi = 2},
        delta);
      v(Spec{.key = "hydrostatic_correction", .flag = "hydrostatic-correction",
             .label = "diffuse only the non-hydrostatic part of the pressure"},
        hydrostatic_correction);
      v(Spec{.key = "keep_negative_pressure", .flag = "keep-negative-pressure",
             .label = "keep fluid pressures below zero instead of clamping them to 0"},
        keep_negative_pressure);
    }
  };

  DeltaWcMps() : DeltaWcMps(parameters{}) {}
  explicit DeltaWcMps(const parameters& p) : prm(p) { validate_fields(p, "pressure"); }

  /// Defaults this scheme sets in the other slots of a model's parameters.
  template <class Params>
  static void recommend(Params& p) {
    recommend_integrator(p, recommended_artificial_viscosity, recommended_shifting);
    if constexpr (requires { p.integrator.corrected_gradient; }) p.integrator.corrected_gradient = true;
  }

  [[nodiscard]] static constexpr bool solves(Kind k) noexcept { return k == Kind::Fluid; }

  template <class St>
  [[nodiscard]] typename St::S signal_speed(const St& s) const {
    return s.eos.sound_speed();
  }

  /// The largest step [s] the explicit diffusion allows: on the regular
  /// lattice, linearised (p_j - p_i = (rho0 c0^2 / n0) (n_j - n_i)), the
  /// diffusion multiplies the checkerboard mode of n by 1 - dt mu with
  /// mu = delta h c0 2d/(lambda n0) 2 W_odd (kernels::lattice_checkerboard_weight),
  /// the largest decay rate of any mode; forward Euler is stable for
  /// dt mu <= 2. With dt = C l0 / c0 that is delta C re / l0 <= 1.46 in 2D,
  /// 1.39 in 3D for the cubic kernel at re = 3.1 l0 (0.74 / 0.67 at 2.1 l0):
  /// the defaults (0.93) stay below it, --courant 0.4 would not.
  /// Infinite when delta = 0. W_odd is computed once, by initialize().
  template <class St>
  [[nodiscard]] typename St::S max_time_step(const St& s) const {
    using S = typename St::S;
    if (!(prm.delta > 0)) return std::numeric_limits<S>::infinity();
    const S h = s.kernel.radius() / S(2);
    const S mu = S(prm.delta) * h * s.eos.sound_speed() *
                 operators::laplacian_scale<St::D>(s.reference.n0, s.reference.lambda) * S(2) * S(checkerboard_);
    return S(2) / mu;
  }

  /// n = n0 EOS^-1(p) for the fluid's initial pressure; then p from that n.
  template <class St>
  void initialize(St& s) {
    using S = typename St::S;
    // W_odd, a constant of the run (kernel and spacing), for max_time_step().
    checkerboard_ = double(kernels::lattice_checkerboard_weight<St::D>(s.kernel, s.params.spacing));
    // n / n0 of the lattice's layers under a flat surface, down to the first
    // that is fully supported, for surface_depth().
    layer_ratio_.clear();
    for (int k = 0; layer_ratio_.empty() || layer_ratio_.back() < 1 - 1e-12; ++k)
      layer_ratio_.push_back(double(kernels::lattice_layer_ratio<St::D>(s.kernel, s.params.spacing, k)));
    auto& P = s.particles;
    const S n0 = s.reference.n0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != Kind::Fluid) continue;
      const auto k = static_cast<Eigen::Index>(i);
      const S ratio = s.eos.ratio(P.p[k]);
      if (!std::isfinite(ratio) || !(ratio > S(0))) {
        std::ostringstream m;
        m << "particles: initial pressure " << P.p[k] << " Pa of particle id " << P.id[i]
          << " has no density under the equation of state (it must exceed -rho0 c0^2 / gamma)";
        throw InvalidArgument(m.str());
      }
      P.n[k] = n0 * ratio;
    }
    surface_.assign(P.size(), 0);
    finish(s, false);
  }

  /// D_i [1/s]: the diffusion term of particle i from the current P.n.
  template <class St>
  [[nodiscard]] typename St::S diffusion(const St& s, std::size_t i) const {
    using S = typename St::S;
    const auto c = s.context();
    const auto& P = s.particles;
    const S n0 = s.reference.n0;
    const Vec<St::D, S> rho_g = s.eos.density() * s.params.gravity;
    const auto pressure_of = [&](Index j) { return s.eos.pressure(P.n[j] / n0); };
    DiffusionSum diff{pressure_of, pressure_of(static_cast<Index>(i)), rho_g, prm.hydrostatic_correction};
    c.for_each_pair(i, boundary::fluid(P.kind), diff);
    return diffusion_scale(s) * diff.sum;
  }

  template <class St>
  void update(St& s, typename St::S dt) {
    static_assert(kernels::DifferentiableKernel<typename St::kernel_type>,
                  "pressure::DeltaWcMps needs a kernel with derivative(r) (kernels::DifferentiableKernel)");
    using S = typename St::S;
    using B = typename St::boundary_type;
    auto& P = s.particles;
    const auto c = s.context();
    const S n0 = s.reference.n0;
    const S div_scale = operators::gradient_scale<St::D>(n0);
    const bool exact = prm.exact_rate;
    const S diff_scale = diffusion_scale(s);
    const bool correct = prm.hydrostatic_correction;
    const Vec<St::D, S> rho_g = s.eos.density() * s.params.gravity;
    const auto& kind = P.kind;
    const auto counted = boundary::participants<B, boundary::Use::number_density>(kind);
    const auto continuity = boundary::participants<B, boundary::Use::continuity>(kind);
    const bool shifted = prm.shift_in_rate && s.shift.cols() == P.x.cols() && dt > 0;
    const S inv_dt = shifted ? S(1) / dt : S(0);
    rate_.resize(P.size());
    surface_.resize(P.size());
    ratio_.resize(P.size());
    // The pressure of each fluid particle's evolved n, once per particle
    // rather than once per pair (held in double: exact for S = float too).
    p_of_n_.resize(P.size());
    operators::for_each_target(P.size(), boundary::fluid(kind), [&](std::size_t i) {
      p_of_n_[i] = double(s.eos.pressure(P.n[static_cast<Eigen::Index>(i)] / n0));
    });
    const auto pressure_of = [this](Index j) { return S(p_of_n_[static_cast<std::size_t>(j)]); };
    // Rates from the old n of every neighbour, then the update: the result
    // does not depend on the order of particles or the thread count.
    operators::for_each_target(P.size(), boundary::fluid(kind), [&](std::size_t i) {
      const auto k = static_cast<Eigen::Index>(i);
      const Vec<St::D, S> u_i = shifted ? Vec<St::D, S>(P.u.col(k) + inv_dt * s.shift.col(k)) : Vec<St::D, S>(P.u.col(k));
      DiffusionSum diff{pressure_of, pressure_of(static_cast<Index>(i)), rho_g, correct};
      S count = 0, div = 0;  // div: the exact rate's sum, or the MPS divergence's
      c.for_each_pair(i, operators::All{}, [&](const auto& pr) {
        if (counted(pr.j)) count += pr.w;
        if (continuity(pr.j)) {
          // Only fluid particles shift (walls and dummies move as prescribed).
          const Vec<St::D, S> u_j = shifted && kind[pr.j] == Kind::Fluid
                                        ? Vec<St::D, S>(P.u.col(pr.j) + inv_dt * s.shift.col(pr.j))
                                        : Vec<St::D, S>(P.u.col(pr.j));
          const S approach = (u_j - u_i).dot(pr.r);
          if (exact) {
            div += s.kernel.derivative(pr.d) * approach / pr.d;
          } else
            div += approach * pr.w / pr.r2;
        }
        if (kind[pr.j] == Kind::Fluid) diff(pr);
      });
      surface_[i] = prm.surface_test && s.free_surface.is_surface(count, n0);
      ratio_[i] = double(count / n0);
      const S continuity_rate = exact ? div : -P.n[k] * div_scale * div;
      rate_[i] = double(continuity_rate + diff_scale * diff.sum);
    });
    operators::for_each_target(P.size(), boundary::fluid(kind), [&](std::size_t i) {
      const auto k = static_cast<Eigen::Index>(i);
      P.n[k] += dt * S(rate_[i]);
    });
    finish(s, true);
    if (prm.surface_test && prm.surface_extrapolation) extrapolate_surface(s);
  }

  /// Depth [layers] below the outermost layer of a flat surface at which a
  /// lattice particle has the number-density ratio n / n0 (kernels::lattice_layer_ratio,
  /// interpolated linearly between layers; 0 below the outermost layer's ratio).
  [[nodiscard]] double surface_depth(double ratio) const {
    if (layer_ratio_.empty() || ratio <= layer_ratio_.front()) return 0;
    for (std::size_t k = 1; k < layer_ratio_.size(); ++k)
      if (ratio <= layer_ratio_[k])
        return double(k - 1) + (ratio - layer_ratio_[k - 1]) / (layer_ratio_[k] - layer_ratio_[k - 1]);
    return double(layer_ratio_.size() - 1);
  }

  parameters prm;

 private:
  // The pressure of the free-surface particles (surface_extrapolation). The
  // condition p = 0 holds on the surface, which lies half a spacing beyond the
  // outermost particles' centres (a particle stands for the cell of side l0
  // around it), not at those centres; and the beta-test also flags particles
  // a layer or more inside it (at beta = 0.97 and re = 3.1 l0 the second layer
  // of a flat lattice, n / n0 = 0.960 in 2D, 0.969 in 3D). p = 0 on all of
  // them offsets the whole water body's pressure: measured, still water at
  // l0 = 0.01 m reads at the bed rho g (H - l0) (49 Pa below rho g (H - l0/2),
  // the lowest row's hydrostatic pressure), 15 % low in a 4 cm layer; in 3D at
  // l0 = 0.035 m a 0.14 m layer read 17 % low at the wall. Instead each surface
  // particle takes the value at its centre of the pressure that is linear
  // with the interior's gradient and zero at the surface:
  //   p_i = -d_i n_i . grad p,   d_i = (0.5 + k_i) l0,
  // where grad p is the linear fit (operators::LinearFitSum) of the pressures
  // of the non-surface fluid neighbours, n_i = -grad C / |grad C| the outward
  // normal from the particle concentration (number density participants),
  // and k_i = surface_depth(n_i* / n0) the particle's depth in layers from its
  // recounted number-density deficit. Clamped to [0, the largest neighbouring
  // interior pressure]; the number density follows, n = n0 EOS^-1(p) (tried
  // instead, Zhou at l0 = 0.005 m, P1 face noise / rho g H, 0.025 and 0.037
  // in two runs with this n, 0.011 and 0.013 without the option: n = n0 as
  // with p = 0, 0.026, and still water 0.1 m deep flickers, bed std 3 %
  // rho g H; n of the hydrostatic part d n_i . rho0 g alone, 0.025). Where
  // the fit is ill-posed (a splash, a thin jet with no interior) p stays 0;
  // a second sweep takes the first's surface values in (below).
  // Gravity and the fluid's acceleration enter only through the interior's
  // gradient: a free-falling body (gradient 0) keeps p = 0 at its surface,
  // a hydrostatic one gets rho g d_i. Since the fit reads only interior
  // particles, the result does not depend on the order of the surface
  // particles or the thread count.
  template <class St>
  void extrapolate_surface(St& s) {
    using S = typename St::S;
    constexpr int D = St::D;
    using B = typename St::boundary_type;
    auto& P = s.particles;
    const auto c = s.context();
    const S n0 = s.reference.n0;
    const S l0 = S(s.params.spacing);
    const auto& kind = P.kind;
    const auto counted = boundary::participants<B, boundary::Use::number_density>(kind);
    const auto interior = [&](std::size_t j) { return kind[j] == Kind::Fluid && !surface_[j]; };
    // The value of surface particle i from the neighbours that `known`
    // gives a pressure (value >= 0; < 0: not known); -1 if none can be fitted.
    const auto extrapolate = [&](std::size_t i, const auto& known) {
      operators::LinearFitSum<D, S> fit{.re = s.kernel.radius()};
      Vec<D, S> toward = Vec<D, S>::Zero();  // grad C: towards the neighbours
      S p_max = 0;
      c.for_each_pair(i, operators::All{}, [&](const auto& pr) {
        const auto j = static_cast<std::size_t>(pr.j);
        if (counted(j)) toward += (pr.w / pr.r2) * pr.r;
        const S pj = known(j);
        if (pj >= 0) {
          fit.add(pr.r, pr.w, pj);
          p_max = std::max(p_max, pj);
        }
      });
      const auto f = fit.solve();
      if (!f || !(toward.norm() > S(0))) return -1.0;
      const S d = (S(0.5) + S(surface_depth(ratio_[i]))) * l0;
      const S p = std::clamp(d * toward.normalized().dot(f->gradient), S(0), p_max);
      return std::isfinite(p) ? double(p) : -1.0;
    };
    // First from the interior alone; then, where that fit is ill-posed, from
    // the interior and the surface particles the first sweep gave a value:
    // under a flat surface the outermost layer's interior neighbours are the
    // third layer (and a fourth at w(3 l0), 1e-3 of it), too thin a band for
    // a vertical gradient, and its second sweep reads the second layer too.
    // Each sweep reads only what the one before wrote: no order dependence.
    surface_p_.assign(P.size(), -1);
    operators::for_each_target(P.size(), boundary::fluid(kind), [&](std::size_t i) {
      if (surface_[i]) surface_p_[i] = extrapolate(i, [&](std::size_t j) { return interior(j) ? P.p[j] : S(-1); });
    });
    second_p_ = surface_p_;
    operators::for_each_target(P.size(), boundary::fluid(kind), [&](std::size_t i) {
      if (surface_[i] && surface_p_[i] < 0)
        second_p_[i] = extrapolate(i, [&](std::size_t j) {
          return interior(j) ? P.p[j] : kind[j] == Kind::Fluid ? S(surface_p_[j]) : S(-1);
        });
    });
    operators::for_each_target(P.size(), boundary::fluid(kind), [&](std::size_t i) {
      if (!(second_p_[i] > 0)) return;
      const auto k = static_cast<Eigen::Index>(i);
      P.p[k] = S(second_p_[i]);
      P.n[k] = n0 * s.eos.ratio(P.p[k]);
    });
  }

  // delta h c0 kappa 2d/(lambda n0), kappa = n0 / (rho0 c0^2), h = re / 2.
  template <class St>
  [[nodiscard]] typename St::S diffusion_scale(const St& s) const {
    using S = typename St::S;
    const S h = s.kernel.radius() / S(2);
    const S c0 = s.eos.sound_speed();
    return S(prm.delta) * h * c0 * (s.reference.n0 / (s.eos.density() * c0 * c0)) *
           operators::laplacian_scale<St::D>(s.reference.n0, s.reference.lambda);
  }

  // p from the evolved n; 0 on the free surface (when known) and, unless
  // kept, for negative values.
  template <class St>
  void finish(St& s, bool surface_known) const {
    using S = typename St::S;
    auto& P = s.particles;
    const S n0 = s.reference.n0;
    const bool clamp = !prm.keep_negative_pressure;
    operators::for_each_target(P.size(), boundary::fluid(P.kind), [&](std::size_t i) {
      const auto k = static_cast<Eigen::Index>(i);
      S p = s.eos.pressure(P.n[k] / n0);
      if (surface_known && surface_[i]) {
        p = 0;
        P.n[k] = n0;
      } else if (clamp && p < 0) p = 0;
      P.p[k] = p;
    });
  }

  std::vector<double> rate_;            // dn/dt of this step [1/s] (workspace)
  std::vector<double> p_of_n_;          // EOS pressure of the evolved n of this step [Pa] (workspace)
  std::vector<unsigned char> surface_;  // free-surface flags of this step (workspace)
  std::vector<double> ratio_;           // recounted n* / n0 of this step (workspace)
  std::vector<double> surface_p_;       // extrapolated surface pressures [Pa], -1: none (workspace)
  std::vector<double> second_p_;        // the same after the second sweep (workspace)
  std::vector<double> layer_ratio_;     // kernels::lattice_layer_ratio by depth (set by initialize())
  double checkerboard_ = 0;             // W_odd of the lattice (set by initialize())
};

}  // namespace mps::pressure
