#pragma once
// Semi-implicit MPS (Koshizuka & Oka 1996): the pressure from a pressure
// Poisson equation (PPE) at the predicted positions, solved each step. With
// the mixed source term of Tanaka & Masunaga (2010, J. Comput. Phys.
// 229:4279), which blends the velocity divergence with the number-density
// deviation, and the artificial compressibility of Ikeda et al. (2001):
//
//   <lap p>_i - (rho0 alpha / dt^2) p_i
//       = (1 - gamma) (rho0 / dt) <div u*>_i - gamma (rho0 / dt^2) (n*_i - n0) / n0
//
// <lap p>_i = 2d/(lambda n0) sum_j (p_j - p_i) w_ij over the neighbours the
// boundary admits for Use::pressure_poisson (fluid and walls for
// WallAndDummy; dummies do not enter), <div u*> over all neighbours. The
// unknowns are the fluid particles and the wall particles (the kinds the
// boundary admits) that are not on the free surface (n* < beta n0: Dirichlet
// p = 0) and, for walls, have a fluid particle within re (walls away from the
// water get p = 0). Multiplied by -lambda n0 / (2d) each row reads
//   sum_j w_ij (p_i - p_j) + (lambda n0 / 2d)(rho0 alpha / dt^2) p_i = -(lambda n0 / 2d) rhs_i,
// a symmetric matrix (w_ij = w_ji, the same lambda and n0 in every row) with a
// positive diagonal that dominates: symmetric positive definite, solved by
// Eigen's conjugate gradient with a diagonal (Jacobi) preconditioner, warm
// started from the last pressure. The matrix is assembled in parallel from the
// neighbour list into storage reused between steps. A solve that does not
// reach the tolerance within the iteration cap stops the run, naming the
// step, the time, the iterations and the residual.
//
// alpha: by default the compressibility of the model's equation of state,
// alpha = 1 / (rho0 c0^2), with the case's artificial sound speed (c0 = 10
// u_max, Mach <= 0.1): the fluid is as compressible as in WC-MPS, but the
// pressure is implicit in it, so the step is not bound by c0. In the
// Zhou et al. (1999) case at l0 = 0.01 m (C = 0.1) the P1 face sensor's noise
// (RMS of the raw signal minus its 20 ms average, t* in [3.2, 5]) is
// 0.37 rho g H with alpha = 1e-9 1/Pa (nearly incompressible), 0.11 with
// 1e-7, 0.072 with 1e-6 (c0 = 32 m/s; Zhou's c0 is 34 m/s) and 0.037 with
// 1e-5, its mean 0.33-0.36 in every run; the conjugate gradient needs 177
// iterations per step at 1e-9 and 13 at 1e-6; with the default (8.5e-7 1/Pa
// there) 0.096 and 13. A nearly incompressible fluid turns the particle-scale
// error of the number density into pressure spikes. The price: still water
// must compress by about alpha p / gamma (1 % at a 0.5 m depth) to carry its
// weight, so a tank at rest overshoots to ~1.3 rho g H in its first 0.05 s
// before it settles (at 1e-9 the first step is hydrostatic). Tried in the
// Zhou case (before the defaults of 2026-12-18, below): the divergence
// replaced by the exact rate of the number density, -(1/n0) dn/dt (Khayyer
// & Gotoh 2009's higher-order source), noise 0.083 but the Martin & Moyce
// (n^2 = 2, a/40) front error 9.4 % against 8.8 %; particle shifting
// A = 0.01 alone, noise 0.050 and 9.6 %.
//
// Density diffusion (diffusion = delta > 0; 0.6 by default, below): the number
// density in the source term is n*_i + dn_i, where the offset dn is state
// (State::dn, saved in checkpoints) that follows each fluid particle and
// grows by, after each solve,
//   dn_i += dt delta h c0 alpha n0 2d/(lambda n0) sum_j [p_j - p_i - rho0 g.r_ij] w_ij
// over pairs of fluid unknowns (h = re/2, r_ij = x_j - x_i, p the solved
// pressure): the hydrostatic-consistent diffusion of delta-SPH (Molteni &
// Colagrossi 2009, eq. 11; Antuono et al. 2012), written as for
// pressure::DeltaWcMps, with alpha n0 converting a pressure into a number
// density. The recount n* still follows the particles; the offset, which
// remembers from step to step, smooths the particle-scale part of the
// deviation that the recount alone turns into pressure noise. It is zero
// for a hydrostatic p, its pair terms are antisymmetric (the rates sum to
// zero), and a particle on the free surface (or off the system) has dn = 0.
// Measured on Zhou (l0 = 0.01 m, C = 0.1, to 1.3 s, one run each; P1 face
// noise as the validation report defines it, its mean / rho g H, H2 RMS
// error): off 0.096, 0.33, 0.037 m; delta = 0.1 / 0.3 / 0.6 / 1.0: 0.070 /
// 0.056 / 0.058 / 0.065, mean 0.31 / 0.29 / 0.27 / 0.27, H2 0.038-0.039 m
// (the noise measure itself varies by about +-20 % between neighbouring
// settings); with particle shifting A = 0.01, delta = 0.3: 0.049, mean 0.34;
// delta = 0.6: 0.042, mean 0.32, H2 0.041 m, 78 s against 61 s off (at C =
// 0.2: 0.043, 0.31, 0.037 m, 34 s). Martin & Moyce (n^2 = 2, a/40) Z / H error:
// off 8.8 % / 3.3 %, delta = 0.6 9.2 % / 5.9 %, with A = 0.01 9.4 % / 5.2 %.
// Still water (l0 = 0.02 m, delta = 0.6): bed-pressure std 0.11 % of rho g H
// against 0.26 %, mean 0.6 % lower. Smoothing in space instead (the
// deviation replaced by half or all of its kernel average over the unknowns,
// no memory): 0.079 and 0.11. (Those runs had no artificial viscosity, below.)
//
// Defaults since 2026-12-18: delta = 0.6, with the artificial viscosity
// alpha = 0.02 and particle shifting A = 0.05 that the scheme recommends to the
// integrator (recommend()). Until then the integrator took its artificial
// viscosity nu_art = alpha c l0 / (2 (D + 2)) with c the scheme's signal
// speed, 0 here, so every run above had none whatever --alpha said; it now
// takes the equation of state's c0. The shifting is per step, and this
// scheme's steps are about 5 x WC-MPS's, so A = 0.05 is per unit time about
// the diffusive WC-MPS's 0.01. Zhou (l0 = 0.01 m, C = 0.1, to 1.3 s, one run
// each; P1 face noise, mean / rho g H, H1 / H2 RMS error):
//   none of the three        0.083, 0.33, 0.025 / 0.037 m
//   alpha 0.02 / 0.05 / 0.1  0.047 / 0.032 / 0.029, mean 0.31 / 0.27 / 0.21
//   A = 0.05 / 0.1           0.053 / 0.063, mean 0.42
//   A = 0.05, delta = 0.6    0.040, 0.37
//   all three (default)      0.022, 0.33, 0.025 / 0.038 m
//   alpha 0.05, A, delta     0.019, 0.31, 0.027 / 0.040 m
// and the Martin & Moyce (n^2 = 2, a/40) Z / H error 8.4 % / 2.2 % with all
// three (7.8 % / 2.0 % with alpha = 0.05; none: 8.8 % / 3.3 %): the
// viscosity slows the front, shifting and diffusion no longer move it away
// from the measurement. Tried and left: the corrected gradient (its P1 mean
// 0.40 and H1 / H2 0.021 / 0.033 m are closer to the experiment, but the
// noise 0.096 and the Martin & Moyce front 10.9 %); walls out of the
// equation with a hydrostatic Neumann condition (each wall neighbour a ghost
// at p_i + rho0 g.r_ij, the walls then extrapolated from the fluid): 0.12;
// a collision distance of 0.4 / 0.75 / 0.85 l0: 0.12 / 0.075 / 0.067;
// negative pressures kept: 0.21 at a mean of 0.07; a smaller step (C = 0.05)
// with delta = 0.6 / 1.2: 0.059 / 0.064; nearly incompressible with the small
// gamma of Tanaka & Masunaga (alpha = 1e-9 1/Pa, gamma = 0.01 / 0.05,
// A = 0.05): 0.20 / 0.19. A softer fluid is quieter (alpha = 1e-5 1/Pa with
// A = 0.01: 0.023) but compresses by about 10 % at a 0.5 m depth (c = 10 m/s
// where the flow reaches 3.4 m/s), which the water levels would show.
//
// gamma = 0.5 by default: in still water (1 m x 0.5 m, l0 = 0.02 m, C = 0.1,
// alpha = 1e-9 1/Pa) the bed pressure's standard deviation over t in [0.5, 1]
// s is 0.7 % of its mean with 0.5 and 6 % with 0.01 (the small values of
// Tanaka & Masunaga); C = 0.1 halves the noise of C = 0.2 again. In the Zhou
// case (alpha = 1e-6) gamma = 0.1 / 0.5 / 0.9 give a P1 noise of 0.077 /
// 0.072 / 0.104.
//
// What the two coefficients are: the correction moves a particle by
// -(dt^2/rho) grad p, so the number density after it is, to first order,
// n* + n0 (dt^2/rho) <lap p>, and the equation above is the backward-Euler
// step of a fluid of compressibility alpha / gamma with a bulk viscosity
// rho zeta,
//   (alpha / gamma) p = (n^{n+1} - n0) / n0 - (alpha / gamma) rho zeta div u^{n+1},
//   zeta = (1 - gamma) dt / (rho alpha)  [m^2/s]
// (substitute u^{n+1} = u* - (dt/rho) grad p): gamma sets the sound speed,
// c0 sqrt(gamma) for the default alpha, and the damping of compression
// waves. With the defaults on Zhou (dt ~ 3e-4 s) zeta ~ 0.18 m^2/s. The P1
// noise follows the stiffness, not the damping: at the default stiffness
// (alpha / gamma = 1.7e-6 1/Pa) zeta ~ 0 / 0.02 / 0.18 / 1 m^2/s (gamma = 1 /
// 0.9 / 0.5 / 0.15) give 0.105 / 0.088 / 0.083 / 0.103, and at the
// stiffness of c0 (8.5e-7 1/Pa) zeta ~ 1 / 3 m^2/s give 0.107 / 0.127 (one
// run each, 2026-12-17; the noise measure varies by about +-20 % between
// runs of neighbouring settings).
//
// Negative pressures (tension) are set to 0 after the solve unless
// keep_negative_pressure, as in WC-MPS; the correction uses the minimum-form
// gradient. No sound speed: signal_speed() is 0, so the time step follows the
// flow speed (C l0 / |u|max), the fall of a particle over l0 and the viscous limit.

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "mps/boundary/concept.hpp"
#include "mps/core/error.hpp"
#include "mps/core/parameter.hpp"
#include "mps/operators/divergence.hpp"
#include "mps/operators/number_density.hpp"
#include "mps/pressure/concept.hpp"

namespace mps::pressure {

struct SemiImplicitParameters {
  double relaxation = 0.5;        ///< gamma of the mixed source term [-], in [0, 1]
  /// alpha [1/Pa]: artificial compressibility; unset (NaN): 1 / (rho0 c0^2)
  /// of the model's equation of state
  double compressibility = std::numeric_limits<double>::quiet_NaN();
  /// delta [-]: density diffusion of the number-density offset (0: off)
  double diffusion = 0.6;
  double tolerance = 1e-8;        ///< relative residual |A p - b| / |b| the solve must reach
  int max_iterations = 2000;      ///< conjugate-gradient iteration cap
  bool keep_negative_pressure = false;

  template <class V>
  void describe(V& v) {
    v(Spec{.key = "relaxation", .flag = "relaxation", .label = "PPE relaxation coefficient (gamma)",
           .note = "weight of the number-density deviation in the source term (Tanaka & Masunaga 2010)", .lo = 0,
           .hi = 1},
      relaxation);
    v(Spec{.key = "compressibility_1_Pa", .flag = "compressibility", .label = "artificial compressibility (alpha)",
           .unit = "1/Pa", .note = "default: 1 / (rho0 c0^2), the equation of state's compressibility", .lo = 0,
           .hi = 1e-3, .may_be_unset = true},
      compressibility);
    v(Spec{.key = "diffusion", .flag = "diffusion", .label = "density diffusion of the PPE's number density (delta)",
           .note = "dn += dt delta h c0 alpha n0 <lap (p - p_hydrostatic)>, h = re/2; 0 switches it off", .lo = 0,
           .hi = 2},
      diffusion);
    v(Spec{.key = "tolerance", .flag = "tolerance", .label = "PPE solver relative tolerance", .lo = 0, .hi = 1,
           .lo_open = true, .hi_open = true},
      tolerance);
    v(Spec{.key = "max_iterations", .flag = "max-iterations", .label = "PPE solver iteration cap", .lo = 1, .hi = 1e8},
      max_iterations);
    v(Spec{.key = "keep_negative_pressure", .flag = "keep-negative-pressure",
           .label = "keep fluid pressures below zero instead of clamping them to 0"},
      keep_negative_pressure);
  }
};

class SemiImplicit {
 public:
  static constexpr std::string_view name =
      "semi-implicit MPS: pressure Poisson equation, mixed source (Koshizuka & Oka 1996; Tanaka & Masunaga 2010)";
  using parameters = SemiImplicitParameters;

  /// The artificial viscosity this scheme recommends to the integrator (with
  /// the equation of state's c0, as in WC-MPS).
  static constexpr double recommended_artificial_viscosity = 0.02;
  /// The particle shifting coefficient it recommends (per step: its steps are
  /// about 5 x WC-MPS's, so per unit time about the diffusive WC-MPS's 0.01).
  static constexpr double recommended_shifting = 0.05;

  /// Defaults this scheme sets in the other slots of a model's parameters.
  template <class Params>
  static void recommend(Params& p) {
    recommend_integrator(p, recommended_artificial_viscosity, recommended_shifting);
  }

  SemiImplicit() : SemiImplicit(parameters{}) {}
  explicit SemiImplicit(const parameters& p) : prm(p) { validate_fields(p, name); }

  /// Fluid and wall particles are unknowns of the equation.
  [[nodiscard]] static constexpr bool solves(Kind k) noexcept { return k == Kind::Fluid || k == Kind::Wall; }

  template <class St>
  [[nodiscard]] typename St::S signal_speed(const St&) const {
    return 0;
  }

  /// Resolves the compressibility: the parameter, or 1 / (rho0 c0^2).
  template <class St>
  void initialize(St& s) {
    const double rho0 = double(s.eos.density()), c0 = double(s.eos.sound_speed());
    alpha_ = std::isnan(prm.compressibility) ? 1 / (rho0 * c0 * c0) : prm.compressibility;
  }

  template <class St>
  void update(St& s, typename St::S dt) {
    using S = typename St::S;
    constexpr int D = St::D;
    using B = typename St::boundary_type;
    using boundary::Use;
    auto& P = s.particles;
    const auto c = s.context();
    const auto n = P.size();
    const S n0 = s.reference.n0, rho = s.eos.density();
    const auto& kind = P.kind;

    // n* of every fluid and wall particle, and which of them are unknowns.
    const auto counted = boundary::participants<B, Use::number_density>(kind);
    const auto solved = [&](std::size_t i) { return solves(kind[i]) && B::takes_part(Use::pressure_poisson, kind[i]); };
    operators::for_each_target(n, solved, [&](std::size_t i) {
      operators::NumberDensitySum<S> ns;
      c.for_each_pair(i, counted, ns);
      P.n[static_cast<Eigen::Index>(i)] = ns.sum;
    });
    // One row per particle of a solved kind (a fixed size between steps, so the
    // storage is reused); rows of particles that are not unknowns this step
    // (free surface, dry walls) are identity rows with p = 0.
    unknown_.assign(n, -1);
    rows_.clear();
    active_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (!solved(i)) continue;
      bool active = !s.free_surface.is_surface(P.n[static_cast<Eigen::Index>(i)], n0);
      if (active && kind[i] != Kind::Fluid) {  // a wall takes part only next to the water
        bool wet = false;
        c.for_each_within(i, c.w.radius(), [&](std::size_t j) { return kind[j] == Kind::Fluid; },
                          [&](Index, const auto&, S) { wet = true; });
        active = wet;
      }
      unknown_[i] = static_cast<long>(rows_.size());
      rows_.push_back(static_cast<Index>(i));
      active_.push_back(active);
      if (!active) {
        P.p[static_cast<Eigen::Index>(i)] = 0;
        s.dn[static_cast<Eigen::Index>(i)] = 0;  // a surface particle's n is not diffused
      }
    }
    const auto m = static_cast<Eigen::Index>(rows_.size());
    if (m == 0) return;

    // Matrix rows: count, then fill (sorted columns), in parallel.
    const auto poisson = boundary::participants<B, Use::pressure_poisson>(kind);
    const auto coupled = [&](std::size_t j) { return unknown_[j] >= 0 && active_[std::size_t(unknown_[j])]; };
    const double half_lap = double(s.reference.lambda * n0) / double(2 * D);
    const double diag_extra = half_lap * double(rho) * alpha_ / double(dt * dt);
    const double gamma = prm.relaxation;
    count_.assign(static_cast<std::size_t>(m) + 1, 0);
    operators::for_each_target(static_cast<std::size_t>(m), operators::All{}, [&](std::size_t k) {
      int cnt = 1;
      if (active_[k]) c.for_each_pair(rows_[k], poisson, [&](const auto& p) { cnt += coupled(p.j); });
      count_[k + 1] = cnt;
    });
    for (std::size_t k = 0; k < static_cast<std::size_t>(m); ++k) count_[k + 1] += count_[k];
    if (A_.rows() != m) A_.resize(m, m);
    A_.resizeNonZeros(count_.back());
    std::copy(count_.begin(), count_.end(), A_.outerIndexPtr());
    b_.resize(m);
    x_.resize(m);
    const auto divergence_take = boundary::participants<B, Use::velocity_gradient>(kind);
    const S gscale = operators::gradient_scale<D>(n0);
    operators::for_each_target(static_cast<std::size_t>(m), operators::All{}, [&](std::size_t k) {
      const std::size_t i = rows_[k];
      const auto ii = static_cast<Eigen::Index>(i);
      const auto kk = static_cast<Eigen::Index>(k);
      int* inner = A_.innerIndexPtr() + count_[k];
      double* value = A_.valuePtr() + count_[k];
      if (!active_[k]) {  // p = 0
        inner[0] = int(k);
        value[0] = 1;
        b_[kk] = 0;
        x_[kk] = 0;
        return;
      }
      thread_local std::vector<std::pair<int, double>> entries;
      entries.clear();
      double diag = diag_extra;
      c.for_each_pair(i, poisson, [&](const auto& p) {
        diag += double(p.w);
        if (coupled(p.j)) entries.emplace_back(int(unknown_[p.j]), -double(p.w));
      });
      entries.emplace_back(int(k), diag);
      std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (std::size_t e = 0; e < entries.size(); ++e) {
        inner[e] = entries[e].first;
        value[e] = entries[e].second;
      }
      operators::DivergenceSum<D, S> div(P.u, i);
      c.for_each_pair(i, divergence_take, div);
      const double rhs = (1 - gamma) * double(rho) / double(dt) * double(gscale * div.sum) -
                         gamma * double(rho) / double(dt * dt) * double(P.n[ii] + s.dn[ii] - n0) / double(n0);
      b_[kk] = -half_lap * rhs;
      x_[kk] = double(P.p[ii]);  // warm start
    });
    last_unknowns_ = static_cast<long>(std::count(active_.begin(), active_.end(), true));

    cg_.setTolerance(prm.tolerance);
    cg_.setMaxIterations(prm.max_iterations);
    cg_.compute(A_);
    x_ = cg_.solveWithGuess(b_, x_);
    const long it = static_cast<long>(cg_.iterations());
    last_iterations_ = it;
    last_residual_ = double(cg_.error());
    total_iterations_ += it;
    max_iterations_seen_ = std::max(max_iterations_seen_, it);
    ++solves_;
    if (cg_.info() != Eigen::Success) {
      std::ostringstream msg;
      msg << "pressure Poisson equation not solved at step " << s.step << ", t = " << s.time << " s: " << it
          << " conjugate-gradient iterations (cap " << prm.max_iterations << ") left the relative residual at "
          << cg_.error() << " > tolerance " << prm.tolerance << " (" << last_unknowns_ << " unknowns)";
      throw SimulationError(msg.str());
    }
    if (prm.diffusion > 0) {
      diffusion_rates(s, x_, rate_);
      for (std::size_t k = 0; k < static_cast<std::size_t>(m); ++k)
        s.dn[static_cast<Eigen::Index>(rows_[k])] += dt * S(rate_[k]);
    }
    const bool clamp = !prm.keep_negative_pressure;
    operators::for_each_target(static_cast<std::size_t>(m), operators::All{}, [&](std::size_t k) {
      const S p = S(x_[static_cast<Eigen::Index>(k)]);
      P.p[static_cast<Eigen::Index>(rows_[k])] = clamp && p < 0 ? S(0) : p;
    });
  }

  /// The diffusion's rate of change of the number-density offset, row by row
  /// of the last assembled system, for the pressures p of those rows:
  ///   rate_i = delta h c0 alpha n0 2d/(lambda n0) sum_j [p_j - p_i - rho0 g.r_ij] w_ij
  /// over pairs of fluid unknowns (0 for other rows). Antisymmetric pair
  /// terms: the rates sum to zero; zero for a hydrostatic p.
  template <class St>
  void diffusion_rates(const St& s, const Eigen::VectorXd& p, std::vector<double>& rate) const {
    using S = typename St::S;
    constexpr int D = St::D;
    const auto c = s.context();
    const auto& kind = s.particles.kind;
    const auto m = rows_.size();
    const Vec<D, S> rho_g = s.eos.density() * s.params.gravity;
    const double h = double(c.w.radius()) / 2, n0 = double(s.reference.n0);
    const double coef = prm.diffusion * h * double(s.eos.sound_speed()) * alpha_ * n0 * double(2 * D) /
                        (double(s.reference.lambda) * n0);
    const auto fluid_unknown = [&](std::size_t j) {
      return kind[j] == Kind::Fluid && unknown_[j] >= 0 && active_[std::size_t(unknown_[j])];
    };
    rate.assign(m, 0.0);
    operators::for_each_target(m, operators::All{}, [&](std::size_t k) {
      const std::size_t i = rows_[k];
      if (!active_[k] || kind[i] != Kind::Fluid) return;
      const double p_i = p[static_cast<Eigen::Index>(k)];
      double sum = 0;
      c.for_each_pair(i, fluid_unknown, [&](const auto& pr) {
        sum += (p[unknown_[pr.j]] - p_i - double(rho_g.dot(pr.r))) * double(pr.w);
      });
      rate[k] = coef * sum;
    });
  }

  /// Iterations and residuals of the solves so far (run.json, progress).
  [[nodiscard]] long solves_done() const noexcept { return solves_; }
  [[nodiscard]] double mean_iterations() const noexcept { return solves_ ? double(total_iterations_) / solves_ : 0; }
  [[nodiscard]] long max_iterations_used() const noexcept { return max_iterations_seen_; }
  [[nodiscard]] long last_iterations() const noexcept { return last_iterations_; }
  [[nodiscard]] double last_residual() const noexcept { return last_residual_; }
  [[nodiscard]] long last_unknowns() const noexcept { return last_unknowns_; }
  /// The compressibility alpha [1/Pa] the solves use (set by initialize()).
  [[nodiscard]] double compressibility() const noexcept { return alpha_; }
  /// The matrix of the last step (one row per fluid or wall particle, in
  /// particle order; identity rows for those held at p = 0), for tests.
  [[nodiscard]] const Eigen::SparseMatrix<double, Eigen::RowMajor, int>& matrix() const noexcept { return A_; }
  [[nodiscard]] const std::vector<Index>& rows() const noexcept { return rows_; }
  [[nodiscard]] bool row_is_unknown(std::size_t k) const noexcept { return active_[k]; }

  parameters prm;

 private:
  std::vector<long> unknown_;
  std::vector<Index> rows_;
  std::vector<bool> active_;
  std::vector<int> count_;
  std::vector<double> rate_;
  Eigen::SparseMatrix<double, Eigen::RowMajor, int> A_;
  Eigen::VectorXd b_, x_;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double, Eigen::RowMajor, int>, Eigen::Lower | Eigen::Upper,
                           Eigen::DiagonalPreconditioner<double>>
      cg_;
  long solves_ = 0, total_iterations_ = 0, max_iterations_seen_ = 0, last_iterations_ = 0, last_unknowns_ = 0;
  double last_residual_ = 0;
  double alpha_ = 0;
};

}  // namespace mps::pressure
