#pragma once
// The fractional step of MPS (Koshizuka & Oka 1996), with the two half-steps
// of WC-MPS (Shakibaeinia & Jin 2010; Jafari Nodoushan et al. 2015, sec. 5):
//
//  prediction   u* = u + dt [ <lap (nu u)> + g ]                   (eq. 14-15)
//               x* = x + dt u*                                     (eq. 16)
//                    (+ dr, the optional particle shifting)
//  pressure     the model's pressure scheme: P.n, P.p of the fluid at x*,
//               then the boundary's particles
//  correction   u' = -(dt/rho0) <grad p>  (minimum form, Koshizuka et al. 1998)
//               u = u* + u',  x = x* + dt u'
//  collision    particles closer than a fraction of l0 lose their approach
//               velocity (Koshizuka et al. 1998), a guard against wall penetration
//
// Choices where the paper is silent: the spatially varying viscosity enters as
// nu_i <lap u>_i with nu_i = nu + nu_t,i over the neighbours the boundary
// admits for the viscosity, plus an artificial viscosity nu_art over those it
// admits for it (fluid only, for WallAndDummy), the continuum limit of
// Monaghan's artificial viscosity, nu_art = alpha c0 l0 / (2 (D + 2)) with c0 the
// equation of state's sound speed (Monaghan 2005, Rep. Prog. Phys. 68:1703);
// also for a scheme with no signal speed (semi-implicit MPS, whose fluid is
// as compressible as the equation of state's; it recommends alpha = 0.02).
// Without it the particle noise of WC-MPS grows without bound in still water
// (measured: mean speed 0.09 m/s after 1 s in a 0.5 m tank at l0 = 0.02 m).
//
// Time step: dt = C l0 / max(c, |u|max), with c the pressure scheme's signal
// speed (eq. 21 for c = c0), dt <= viscous_number l0^2 / nu_max, and
// dt <= C sqrt(l0 / |g|), the time a particle at rest needs to fall about l0
// (binding only for a scheme with no sound speed, whose first steps have no
// velocity to go by), and dt <= the pressure scheme's max_time_step(s) where
// it has one (the diffusive WC-MPS's explicit diffusion). A step below
// min_dt_fraction x the reference step C l0 / c_ref stops the run, c_ref = c,
// or without a sound speed the largest of |u|max, the case's expected speed
// and sqrt(|g| l0).
//
// Every pass is one operator sum per particle (mps/operators), over the
// neighbours the boundary component admits; each pass reads only the fields it
// needs and runs in parallel with a result independent of the thread count.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string_view>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "mps/boundary/concept.hpp"
#include "mps/core/error.hpp"
#include "mps/core/parameter.hpp"
#include "mps/integrators/concept.hpp"
#include "mps/operators/gradient.hpp"
#include "mps/operators/laplacian.hpp"

namespace mps::integrators {

struct FractionalStep {
  static constexpr std::string_view name =
      "fractional step: prediction, pressure, correction (Koshizuka & Oka 1996; Shakibaeinia & Jin 2010)";

  struct parameters {
    double courant = 0.2;               ///< C in dt = C l0 / c [-], in (0, 1]
    double viscosity = 1e-6;            ///< molecular kinematic viscosity nu [m^2/s] (water at 20 C)
    double artificial_viscosity = 0.1;  ///< alpha [-]; 0 switches it off
    /// Collision guard (Koshizuka et al. 1998; Lee et al. 2011): a fluid particle
    /// approaching another closer than collision_over_l0 l0 loses the approaching
    /// part of the relative normal velocity, with restitution e. Rarely active in
    /// the bulk; it keeps a fast particle from squeezing between the particles of
    /// one wall layer in a violent impact. 0 switches it off. 3D models default
    /// to collision_over_l0_3d (recommend()).
    double collision_over_l0 = 0.6;
    double restitution = 0.2;       ///< e [-]
    double viscous_number = 0.125;  ///< dt <= viscous_number l0^2 / nu_max
    double min_dt_fraction = 1e-6;  ///< stop if dt < this x C l0 / c
    /// Corrected pressure gradient: M_i^-1 sum_j (p_j - p_hat_i) r_ij w_ij / r_ij^2
    /// (operators::MomentSum), exact for a linear pressure on any arrangement,
    /// where the normalised moment matrix (d/n0) M_i is well conditioned
    /// (smallest eigenvalue >= 0.5: a nearly full support;
    /// elsewhere, e.g. at the free surface and in splashes, the
    /// plain minimum form).
    bool corrected_gradient = false;
    /// Particle shifting (Fickian, after Lind et al. 2012, J. Comput. Phys.
    /// 231:1499, eq. 11): each interior fluid particle moves by
    /// dr_i = -A l0^2 <grad C>_i, <grad C>_i = d/n0 sum_j r_ij w_ij / r_ij^2
    /// (the MPS gradient of the particle concentration), away from where
    /// particles crowd, once a step, from the arrangement a step ends with.
    /// Interior: number density >= shifting_threshold n0, so particles at and
    /// near the free surface (whose concentration gradient is the surface
    /// itself) are not moved. 0 switches it off.
    double shifting = 0;
    double shifting_threshold = 0.99;
    /// Near the free surface only the shift's tangential part (after Lind et
    /// al. 2012, sec. 3.3): a shifted particle with fluid neighbours that the
    /// model's free-surface test flags (on the number density recounted in the
    /// same pass) loses the component of dr_i along
    /// n_i = sum_{j flagged} r_ij w_ij / |...|, the direction towards them.
    /// Why: shifting pulls particles down the concentration gradient, and the
    /// surface's is the kernel's truncation, not crowding. In a draining
    /// reservoir the outermost layers pack (the p = 0 at their centres leaves
    /// them less support than the weight they carry: Kleefsman et al. 2005 at
    /// l0 = 0.05 m with the diffusive scheme, the second layer recounts 1.05 n0
    /// at 1 s against the lattice's 0.97 n0, with shifting or without), the
    /// layers below shift away from that crowding, and the whole reservoir
    /// packs to the same recount, 1.06-1.08 n0, which an evolved number density
    /// does not see: the water stands low (H4 0.035 m below the record over
    /// t in [0.8, 2.5] s, 0.020 m without shifting). With the tangential shift
    /// the reservoir below the surface layers recounts 0.98-0.99 n0, as without
    /// shifting; but the Zhou P1 noise at l0 = 0.005 m reads 0.029 rho g H
    /// against 0.011-0.013. Off by default (the README's measurements).
    bool shifting_tangential = false;

    template <class V>
    void describe(V& v) {
      v(Spec{.key = "courant", .flag = "courant", .label = "Courant number (C)", .note = "dt = C l0 / c0", .lo = 0,
             .hi = 1, .lo_open = true},
        courant);
      v(Spec{.key = "viscosity_m2_s", .flag = "viscosity", .label = "molecular kinematic viscosity (nu)",
             .unit = "m^2/s", .lo = 0},
        viscosity);
      v(Spec{.key = "artificial_viscosity_alpha", .flag = "alpha", .label = "artificial viscosity (alpha)",
             .note = "nu_art = alpha c0 l0 / (2 (D + 2)), between fluid particles", .lo = 0, .hi = 1},
        artificial_viscosity);
      v(Spec{.key = "collision_over_l0", .flag = "collision", .label = "collision distance / l0",
             .note = "0 switches the collision guard off", .lo = 0, .hi = 1, .hi_open = true},
        collision_over_l0);
      v(Spec{.key = "restitution", .flag = "restitution", .label = "restitution coefficient (e)", .lo = 0, .hi = 1},
        restitution);
      v(Spec{.key = "viscous_number", .flag = "viscous-number", .label = "viscous number",
             .note = "dt <= viscous_number l0^2 / nu_max", .lo = 0, .hi = 0.5, .lo_open = true},
        viscous_number);
      v(Spec{.key = "min_dt_fraction", .flag = "min-dt-fraction", .label = "min dt fraction",
             .note = "the run stops if dt falls below this x C l0 / c0", .lo = 0, .hi = 1, .lo_open = true,
             .hi_open = true},
        min_dt_fraction);
      v(Spec{.key = "shifting", .flag = "shifting", .label = "particle shifting coefficient (A)",
             .note = "dr = -A l0^2 grad C per step, interior particles; 0 switches it off", .lo = 0, .hi = 0.2},
        shifting);
      v(Spec{.key = "shifting_threshold", .flag = "shifting-threshold", .label = "shifting threshold",
             .note = "particles with n < this x n0 are not shifted", .lo = 0, .hi = 2, .lo_open = true},
        shifting_threshold);
      v(Spec{.key = "shifting_tangential", .flag = "shifting-tangential",
             .label = "within re of a free-surface particle the shift is tangential to the surface",
             .note = "false: the full shift wherever n >= threshold x n0"},
        shifting_tangential);
      v(Spec{.key = "corrected_gradient", .flag = "corrected-gradient",
             .label = "pressure gradient corrected by the moment matrix (exact for linear fields)"},
        corrected_gradient);
    }

    [[nodiscard]] std::vector<std::string> warnings() const {
      std::vector<std::string> w;
      if (courant > 0.5) {
        std::ostringstream m;
        m << "warning: Courant number C = " << courant << " is above 0.5, the largest value the paper found stable";
        w.push_back(m.str());
      }
      return w;
    }
  };

  /// The collision distance / l0 of 3D models. On a cubic lattice the widest
  /// opening of a wall layer is the centre of a lattice square, l0/sqrt(2) =
  /// 0.71 l0 from its four particles (in 2D the gap between two wall particles
  /// is l0/2 from each): at 0.6 l0 a fast fluid particle passes into the wall
  /// there (measured: the SPHERIC Test 2 case, Kleefsman et al. 2005, at
  /// l0 = 0.035 m stopped at t = 0.59 s with a particle in a side wall);
  /// 0.75 l0 closes the opening.
  static constexpr double collision_over_l0_3d = 0.75;

  /// Defaults by dimension, set in a model's parameters (mps::Parameters).
  template <class Params>
  static void recommend(Params& p) {
    if constexpr (Params::D == 3) p.integrator.collision_over_l0 = collision_over_l0_3d;
  }

  FractionalStep() : FractionalStep(parameters{}) {}
  explicit FractionalStep(const parameters& p) : prm(p) { validate_fields(p, name); }

  /// nu_art = alpha c0 l0 / (2 (D + 2)) [m^2/s], c0 the equation of state's
  /// sound speed whatever the pressure scheme (the semi-implicit scheme's
  /// signal speed is 0, and alpha would do nothing with it).
  template <class St>
  [[nodiscard]] typename St::S artificial_kinematic_viscosity(const St& s) const {
    using S = typename St::S;
    return S(prm.artificial_viscosity) * S(s.eos.sound_speed()) * S(s.params.spacing) / S(2 * (St::D + 2));
  }

  /// The time step for the current state; throws SimulationError when it has
  /// collapsed, naming the fastest particle.
  template <class St>
  [[nodiscard]] typename St::S time_step(const St& s) const {
    using S = typename St::S;
    const auto& P = s.particles;
    S umax2 = 0, numax = 0;
    std::size_t fastest = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != Kind::Fluid) continue;
      const S v2 = P.u.col(static_cast<Eigen::Index>(i)).squaredNorm();
      if (v2 > umax2) {
        umax2 = v2;
        fastest = i;
      }
      numax = std::max(numax, s.nu_t[static_cast<Eigen::Index>(i)]);
    }
    const S C = S(prm.courant), l0 = s.params.spacing;
    const S c = s.pressure.signal_speed(s);
    const S g = s.params.gravity.norm();
    const S c_ref = c > 0 ? c : std::max({std::sqrt(umax2), S(s.params.expected_max_speed), std::sqrt(g * l0)});
    const S reference = C * l0 / c_ref;
    S dt = c > 0 ? reference : std::numeric_limits<S>::infinity();
    if (umax2 > 0) dt = std::min(dt, C * l0 / std::sqrt(umax2));
    if (g > 0) dt = std::min(dt, C * std::sqrt(l0 / g));
    const S nu = S(prm.viscosity) + artificial_kinematic_viscosity(s) + numax;
    if (nu > 0) dt = std::min(dt, S(prm.viscous_number) * l0 * l0 / nu);
    if constexpr (requires { s.pressure.max_time_step(s); }) dt = std::min(dt, S(s.pressure.max_time_step(s)));
    if (!(dt >= S(prm.min_dt_fraction) * reference) || !std::isfinite(dt)) {
      std::ostringstream m;
      m << "time step collapsed: dt = " << dt << " s is below " << prm.min_dt_fraction << " x the reference step "
        << reference << " s at " << s.where(fastest) << ", |u| = " << std::sqrt(umax2) << " m/s";
      throw SimulationError(m.str());
    }
    return dt;
  }

  template <class St>
  void step(St& s) const {
    constexpr int D = St::D;
    using S = typename St::S;
    using B = typename St::boundary_type;
    using boundary::Use;
    auto& P = s.particles;
    auto& T = s.pass_seconds;
    auto clock = std::chrono::steady_clock::now();
    const S dt = time_step(s);
    s.dt = dt;
    const S n0 = s.reference.n0;
    const S l0 = s.params.spacing;
    const auto& kind = P.kind;
    const auto fluid = boundary::fluid(kind);

    s.boundary.prescribe_motion(s);

    // --- prediction: viscosity and gravity --------------------------------
    St::lap(T.prediction, clock);
    refresh_neighbors(s);
    St::lap(T.neighbors, clock);
    const auto c = s.context();
    const S lap_scale = operators::laplacian_scale<D>(n0, s.reference.lambda);
    const Vec<D, S> g = s.params.gravity;
    const S nu0 = S(prm.viscosity);
    const S nu_art = artificial_kinematic_viscosity(s);
    const auto viscous = boundary::participants<B, Use::viscosity>(kind);
    const auto artificial = boundary::participants<B, Use::artificial_viscosity>(kind);
    const auto gradient = boundary::participants<B, Use::velocity_gradient>(kind);
    constexpr bool turbulent = St::turbulence_type::enabled;
    // One pass over the pairs at x^n: the eddy viscosity's velocity gradient and
    // the viscous Laplacians read the same neighbours and velocities, and
    // nu_t,i enters only particle i's own viscous term. The particle shifting
    // (parameters::shifting) reads the same pairs too, so it is summed here,
    // from the arrangement the last step ended with, and moves the particle
    // with the prediction: the displacement it would have had at the end of
    // the last step, without a pass of its own (the viscous terms are read one
    // shift earlier).
    const auto counted = boundary::participants<B, Use::number_density>(kind);
    const S shift_scale = -S(prm.shifting) * l0 * l0 * operators::gradient_scale<D>(n0);
    const S interior = S(prm.shifting_threshold) * n0;
    const bool tangential = prm.shifting_tangential;
    const auto predict = [&]<bool Shift>(std::bool_constant<Shift>) {
      if constexpr (Shift) {
        if (s.shift.cols() != P.x.cols()) s.shift.setZero(D, P.x.cols());
        if (tangential && s.scratch.size() != P.x.cols()) s.scratch.setZero(P.x.cols());
      }
      const auto either = [&](std::size_t j) {
        return viscous(j) || (turbulent && gradient(j)) || (Shift && counted(j));
      };
      operators::for_each_target(P.size(), fluid, [&](std::size_t i) {
        auto grad = s.turbulence.pair_term(P.u, i);
        operators::LaplacianSum<VecField<D, S>> lap(P.u, i), lap_art(P.u, i);
        S count = 0;
        Vec<D, S> toward = Vec<D, S>::Zero();
        c.for_each_pair(i, either, [&](const auto& p) {
          if constexpr (turbulent)
            if (gradient(p.j)) grad(p);
          if (viscous(p.j)) {
            lap(p);
            if (artificial(p.j)) lap_art(p);
          }
          if constexpr (Shift)
            if (counted(p.j)) {
              count += p.w;
              toward += (p.w / p.r2) * p.r;
            }
        });
        const auto k = static_cast<Eigen::Index>(i);
        const S nu_t = s.turbulence.eddy_viscosity(grad, n0, l0);
        s.nu_t[k] = nu_t;
        s.work.col(k) = dt * (lap_scale * ((nu0 + nu_t) * lap.sum + nu_art * lap_art.sum) + g);
        if constexpr (Shift) {
          s.shift.col(k) = count >= interior ? Vec<D, S>(shift_scale * toward) : Vec<D, S>::Zero();
          if (tangential) s.scratch[k] = count;
        }
      });
      // The tangential shift near the surface (parameters::shifting_tangential),
      // from every fluid particle's count of the pass above.
      if constexpr (Shift)
        if (tangential)
          operators::for_each_target(P.size(), fluid, [&](std::size_t i) {
            const auto k = static_cast<Eigen::Index>(i);
            if (!(s.scratch[k] >= interior)) return;  // not shifted
            Vec<D, S> to_surface = Vec<D, S>::Zero();
            c.for_each_pair(i, fluid, [&](const auto& p) {
              if (s.free_surface.is_surface(s.scratch[p.j], n0)) to_surface += p.w * p.r;
            });
            const S norm = to_surface.norm();
            if (norm > 0) {
              const Vec<D, S> normal = to_surface / norm;
              s.shift.col(k) -= s.shift.col(k).dot(normal) * normal;
            }
          });
      operators::for_each_target(P.size(), fluid, [&](std::size_t i) {
        const auto k = static_cast<Eigen::Index>(i);
        P.u.col(k) += s.work.col(k);
        P.x.col(k) += dt * P.u.col(k);
        if constexpr (Shift) P.x.col(k) += s.shift.col(k);
      });
    };
    if (prm.shifting > 0)
      predict(std::true_type{});
    else
      predict(std::false_type{});
    s.boundary.advance(s, dt);

    // --- pressure at the predicted positions ------------------------------
    St::lap(T.prediction, clock);
    refresh_neighbors(s);
    St::lap(T.neighbors, clock);
    s.pressure.update(s, dt);
    s.boundary.update_pressure(s);
    St::lap(T.pressure, clock);

    // --- correction by the pressure gradient (minimum form) ---------------
    // (-dt/rho0) times the gradient's d/n0, folded into one factor.
    const S grad_scale = -dt / s.eos.density() * S(D) / n0;
    const auto pressured = boundary::participants<B, Use::pressure_gradient>(kind);
    const auto colliding = boundary::participants<B, Use::collision>(kind);
    const bool corrected = prm.corrected_gradient;
    const S moment_scale = S(D) / n0;
    // The collision guard acts on the pairs closer than `col` at the corrected
    // positions. The correction moves a particle by dt |u'|, so such a pair was
    // closer than col + 2 dt max|u'| at x*: this pass records the pairs closer
    // than col + margin, and the guard examines only those when
    // 2 dt max|u'| <= margin (else, rarely, every pair of the list).
    const S col = S(prm.collision_over_l0) * l0;
    const S margin = std::min(S(0.1) * l0, c.w.radius() - col);
    const S capture2 = col > 0 && margin > 0 ? (col + margin) * (col + margin) : S(-1);
    auto& close = s.close_pairs;
    close.resize(static_cast<std::size_t>(max_threads()));
    for (auto& v : close) v.clear();
    const auto admitted = [&](std::size_t j) { return pressured(j) || colliding(j); };
    operators::for_each_target(P.size(), fluid, [&](std::size_t i) {
      auto& mine = close[static_cast<std::size_t>(thread_id())];
      operators::MinimumGradientSum<D, S> grad(P.p, i);
      operators::MomentSum<D, S> moment;
      c.for_each_pair(i, admitted, [&](const auto& p) {
        if (pressured(p.j)) {
          grad(p);
          if (corrected) moment(p);
        }
        if (p.r2 < capture2 && colliding(p.j)) {
          mine.push_back(static_cast<Index>(i));
          mine.push_back(p.j);
        }
      });
      Vec<D, S> g = grad_scale * grad.sum();
      if (corrected) {
        const Eigen::Matrix<S, D, D> A = moment_scale * moment.sum;
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<S, D, D>> eig;
        eig.computeDirect(A, Eigen::EigenvaluesOnly);
        if (eig.eigenvalues()[0] >= S(0.5)) g = A.ldlt().solve(g);
      }
      s.work.col(static_cast<Eigen::Index>(i)) = g;
    });
    const S moved = dt * std::sqrt(apply_correction(s, dt));
    St::lap(T.correction, clock);

    // --- collision guard (Koshizuka et al. 1998) ---------------------------
    if (col > 0) {
      const S e = S(prm.restitution);
      const S col2 = col * col;
      // The impulse on i from one neighbour j at the corrected positions.
      const auto impulse = [&](std::size_t i, Index j, Vec<D, S>& du) {
        const Vec<D, S> r = P.x.col(j) - P.x.col(static_cast<Eigen::Index>(i));
        const S r2 = r.squaredNorm();
        if (!(r2 < col2) || r2 == S(0)) return;
        const S approach = (P.u.col(j) - P.u.col(static_cast<Eigen::Index>(i))).dot(r) / r2;  // < 0 when closing in
        if (approach >= 0) return;
        du += (S(B::collision_share(kind[j])) * (S(1) + e) * approach) * r;
      };
      if (S(2) * moved <= margin && capture2 > 0) {
        // Per thread: runs of (i, j) with the same i, in list order.
        const auto each_run = [&](auto&& f) {
          const auto nt = static_cast<std::ptrdiff_t>(close.size());
#pragma omp parallel for schedule(static, 1)
          for (std::ptrdiff_t t = 0; t < nt; ++t) {
            const auto& v = close[static_cast<std::size_t>(t)];
            for (std::size_t a = 0; a < v.size();) {
              std::size_t b = a;
              while (b < v.size() && v[b] == v[a]) b += 2;
              f(static_cast<std::size_t>(v[a]), a, b, v);
              a = b;
            }
          }
        };
        each_run([&](std::size_t i, std::size_t a, std::size_t b, const std::vector<Index>& v) {
          Vec<D, S> du = Vec<D, S>::Zero();
          for (std::size_t q = a; q < b; q += 2) impulse(i, v[q + 1], du);
          s.work.col(static_cast<Eigen::Index>(i)) = du;
        });
        each_run([&](std::size_t i, std::size_t, std::size_t, const std::vector<Index>&) {
          const auto k = static_cast<Eigen::Index>(i);
          P.u.col(k) += s.work.col(k);
          P.x.col(k) += dt * s.work.col(k);
        });
      } else {
        operators::for_each_target(P.size(), fluid, [&](std::size_t i) {
          Vec<D, S> du = Vec<D, S>::Zero();
          c.for_each_within(i, col, colliding, [&](Index j, const Vec<D, S>&, S) { impulse(i, j, du); });
          s.work.col(static_cast<Eigen::Index>(i)) = du;
        });
        apply_correction(s, dt);
      }
    }
    St::lap(T.collision, clock);

    s.time += dt;
    ++s.step;
  }

  parameters prm;

 private:
  // u += work, x += dt work for the fluid; returns the largest |work|^2.
  template <class St>
  static typename St::S apply_correction(St& s, typename St::S dt) {
    using S = typename St::S;
    auto& P = s.particles;
    const auto n = static_cast<std::ptrdiff_t>(P.size());
    S largest = 0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      if (P.kind[static_cast<std::size_t>(k)] != Kind::Fluid) continue;
      P.u.col(k) += s.work.col(k);
      P.x.col(k) += dt * s.work.col(k);
      largest = std::max(largest, s.work.col(k).squaredNorm());
    }
    return largest;
  }

  static int max_threads() noexcept {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
  }
  static int thread_id() noexcept {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
  }
};

}  // namespace mps::integrators
