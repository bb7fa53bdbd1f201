#pragma once
// The two half-steps of WC-MPS (Shakibaeinia & Jin 2010; SPEC sec. 4):
//
//  prediction   u* = u + dt [ (nu + nu_t) <lap u> + g ]        (SPEC eq. 14-15)
//               r* = r + dt u*                                 (eq. 16)
//  pressure     n* = sum W(r*)                                 (eq. 3)
//               p  = EOS(n*/n0); p = 0 if n* < beta n0         (eq. 20, 22)
//  correction   u' = -(dt/rho) <grad p>   (minimum-pressure form, Koshizuka et al. 1998)
//               u = u* + u',  r = r* + dt u'                   (SPEC sec. 4.3.3)
//  collision    particles closer than a fraction of l0 lose their approach
//               velocity (Koshizuka et al. 1998), a guard against wall penetration
//
// Choices where SPEC marks a gap: the spatially varying viscosity enters as
// nu_i <lap u>_i with nu_i = nu + nu_t,i over all neighbours (walls are
// no-slip for the physical viscosity), plus the artificial viscosity nu_art
// (Parameters::artificial_viscosity) over fluid neighbours only, so that the
// numerical damping adds no wall friction; wall particles get EOS pressure clamped at zero; fluid
// pressure below zero is clamped when Parameters::clamp_negative_pressure
// (the default, as is common in WC-MPS to avoid tensile clustering); moving
// walls are advanced kinematically with their prescribed velocity.
// Each pass is one parallel loop that reads only the fields it needs.

#include <chrono>
#include <string_view>

#include "mps/core/kind.hpp"
#include "mps/core/vec.hpp"

namespace mps::integrators {

struct WcMps {
  static constexpr std::string_view name = "WC-MPS two half-steps (Shakibaeinia & Jin 2010)";

  template <class St>
  void step(St& s) const {
    constexpr int D = St::D;
    using S = typename St::S;
    using B = typename St::boundary_type;
    auto& P = s.particles;
    auto& T = s.pass_seconds;
    auto clock = std::chrono::steady_clock::now();
    const auto n = static_cast<std::ptrdiff_t>(P.size());
    const S dt = s.compute_dt();
    const S n0 = s.reference.n0;
    const S l0 = s.params.spacing;
    const S re2 = s.kernel.radius() * s.kernel.radius();
    const auto& kind = P.kind;
    const auto& w = s.kernel;

    // Moving walls take their prescribed velocity for this step.
    for (std::ptrdiff_t i = 0; i < n; ++i)
      if (P.motion[static_cast<std::size_t>(i)] > 0)
        P.u.col(i) = s.moving_walls[P.motion[static_cast<std::size_t>(i)] - 1u].velocity_at(s.time);

    // --- prediction: viscosity and gravity --------------------------------
    St::lap(T.prediction, clock);
    s.update_neighbors();
    St::lap(T.neighbors, clock);
    const auto is_fluid = [&](std::size_t i) { return kind[i] == Kind::Fluid; };
    if constexpr (St::turbulence_type::enabled)
      s.turbulence.eddy_viscosity(P.x, s.list, w, P.u, n0, l0, s.nu_t, is_fluid);
    St::lap(T.turbulence, clock);
    const S lap_scale = S(2 * D) / (s.reference.lambda * n0);
    const Vec<D, S> g = s.params.gravity;
    const S nu0 = s.params.viscosity;
    const S nu_art = s.params.artificial_kinematic_viscosity();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (kind[static_cast<std::size_t>(i)] != Kind::Fluid) continue;
      const Vec<D, S> xi = P.x.col(i), ui = P.u.col(i);
      Vec<D, S> lap = Vec<D, S>::Zero(), lap_fluid = Vec<D, S>::Zero();
      for (const Index j : s.list[static_cast<std::size_t>(i)]) {
        const S r2 = (P.x.col(j) - xi).squaredNorm();
        if (r2 >= re2) continue;
        const Vec<D, S> term = (P.u.col(j) - ui) * w(std::sqrt(r2));
        lap += term;
        if (kind[j] == Kind::Fluid) lap_fluid += term;
      }
      s.work.col(i) = dt * (lap_scale * ((nu0 + s.nu_t[i]) * lap + nu_art * lap_fluid) + g);
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (kind[k] == Kind::Fluid) {
        P.u.col(i) += s.work.col(i);
        P.x.col(i) += dt * P.u.col(i);
      } else if (P.motion[k] > 0) {
        P.x.col(i) += dt * P.u.col(i);
      }
    }

    // --- pressure from the number density at the predicted positions ------
    St::lap(T.prediction, clock);
    s.update_neighbors();
    St::lap(T.neighbors, clock);
    const bool clamp = s.params.clamp_negative_pressure;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const Kind ki = kind[static_cast<std::size_t>(i)];
      if (!B::has_pressure(ki)) {
        P.n[i] = 0;
        P.p[i] = 0;
        continue;
      }
      const Vec<D, S> xi = P.x.col(i);
      S sum = 0;
      for (const Index j : s.list[static_cast<std::size_t>(i)]) {
        const S r2 = (P.x.col(j) - xi).squaredNorm();
        if (r2 < re2) sum += w(std::sqrt(r2));
      }
      P.n[i] = sum;
      S p = s.eos.pressure(sum / n0);
      if (s.free_surface.is_surface(sum, n0)) p = 0;
      else if (ki == Kind::Wall) p = B::wall_pressure(p);
      else if (clamp && p < 0) p = 0;
      P.p[i] = p;
    }

    if constexpr (B::dummy_pressure_from_walls) {
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[static_cast<std::size_t>(i)] != Kind::Dummy) continue;
        const Vec<D, S> xi = P.x.col(i);
        S sum = 0;
        int count = 0;
        for (const Index j : s.list[static_cast<std::size_t>(i)])
          if (kind[j] == Kind::Wall && (P.x.col(j) - xi).squaredNorm() < re2) {
            sum += P.p[j];
            ++count;
          }
        P.p[i] = count ? sum / S(count) : S(0);
      }
    }

    St::lap(T.pressure, clock);

    // --- correction by the pressure gradient (minimum-pressure form) -------
    const S grad_scale = -dt / s.eos.density() * S(D) / n0;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (kind[static_cast<std::size_t>(i)] != Kind::Fluid) continue;
      const Vec<D, S> xi = P.x.col(i);
      const auto list = s.list[static_cast<std::size_t>(i)];
      S p_hat = P.p[i];
      for (const Index j : list)
        if (B::in_pressure_gradient(kind[j]) && (P.x.col(j) - xi).squaredNorm() < re2) p_hat = std::min(p_hat, P.p[j]);
      Vec<D, S> grad = Vec<D, S>::Zero();
      for (const Index j : list) {
        if (!B::in_pressure_gradient(kind[j])) continue;
        const Vec<D, S> rij = P.x.col(j) - xi;
        const S r2 = rij.squaredNorm();
        if (r2 >= re2) continue;
        grad += ((P.p[j] - p_hat) * w(std::sqrt(r2)) / r2) * rij;
      }
      s.work.col(i) = grad_scale * grad;
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (kind[static_cast<std::size_t>(i)] != Kind::Fluid) continue;
      P.u.col(i) += s.work.col(i);
      P.x.col(i) += dt * s.work.col(i);
    }

    St::lap(T.correction, clock);

    // --- collision guard (Koshizuka et al. 1998) ---------------------------
    const S col = s.params.collision_over_l0 * l0;
    if (col > 0) {
      const S col2 = col * col, e = s.params.restitution;
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[static_cast<std::size_t>(i)] != Kind::Fluid) continue;
        const Vec<D, S> xi = P.x.col(i), ui = P.u.col(i);
        Vec<D, S> du = Vec<D, S>::Zero();
        for (const Index j : s.list[static_cast<std::size_t>(i)]) {
          const Vec<D, S> rij = P.x.col(j) - xi;
          const S r2 = rij.squaredNorm();
          if (r2 >= col2 || r2 == S(0)) continue;
          const S approach = (P.u.col(j) - ui).dot(rij) / r2;  // < 0 when closing in
          if (approach >= 0) continue;
          const S share = kind[j] == Kind::Fluid ? S(0.5) : S(1);  // a wall takes no impulse
          du += (share * (S(1) + e) * approach) * rij;
        }
        s.work.col(i) = du;
      }
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[static_cast<std::size_t>(i)] != Kind::Fluid) continue;
        P.u.col(i) += s.work.col(i);
        P.x.col(i) += dt * s.work.col(i);
      }
    }

    St::lap(T.collision, clock);
    s.time += dt;
    ++s.step;
  }
};

}  // namespace mps::integrators
