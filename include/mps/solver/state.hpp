#pragma once
// Everything a time integrator reads and writes: the particles, the composed
// components, the reference quantities, the neighbour list and the workspace.
// Owned by the Solver; integrators get it by reference.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "mps/boundary/wall_and_dummy.hpp"
#include "mps/core/concepts.hpp"
#include "mps/core/particles.hpp"
#include "mps/kernels/reference.hpp"
#include "mps/solver/parameters.hpp"

namespace mps::solver {

template <class Model>
struct State {
  static constexpr int D = Model::dimension;
  using S = typename Model::scalar;
  using kernel_type = typename Model::kernel;
  using eos_type = typename Model::eos;
  using boundary_type = typename Model::boundary;
  using free_surface_type = typename Model::free_surface;
  using turbulence_type = typename Model::turbulence;
  using neighbors_type = typename Model::neighbors;

  State(Particles<D, S> p, const Parameters<D, S>& prm, const std::vector<boundary::MovingWall<D, S>>& walls)
      : particles(std::move(p)),
        params(prm),
        kernel(prm.effective_radius()),
        eos(prm.density, prm.sound_speed),
        free_surface(prm.beta),
        turbulence(double(prm.smagorinsky)),
        reference(kernels::lattice_reference<D>(kernel, prm.spacing)),
        search(prm.domain_lo, prm.domain_hi, list_radius()),
        moving_walls(walls) {
    const auto n = static_cast<Eigen::Index>(particles.size());
    nu_t = ScalarField<S>::Zero(n);
    work = VecField<D, S>::Zero(D, n);
    dt_cfl = params.courant * params.spacing / params.sound_speed;
  }

  Particles<D, S> particles;
  Parameters<D, S> params;
  kernel_type kernel;
  eos_type eos;
  free_surface_type free_surface;
  turbulence_type turbulence;
  kernels::Reference<S> reference;
  neighbors_type search;
  neighbors::NeighborList list;
  std::vector<boundary::MovingWall<D, S>> moving_walls;

  ScalarField<S> nu_t;   ///< eddy viscosity [m^2/s]
  VecField<D, S> work;   ///< per-particle vector workspace (accelerations, corrections)
  VecField<D, S> x_at_list;  ///< positions when the neighbour list was built

  /// Wall-clock seconds spent in each pass of the step, summed over the run.
  struct PassSeconds {
    double neighbors = 0, turbulence = 0, prediction = 0, pressure = 0, correction = 0, collision = 0, checks = 0;
  } pass_seconds;

  /// Adds the time since `since` to `slot` and restarts the clock.
  static void lap(double& slot, std::chrono::steady_clock::time_point& since) {
    const auto now = std::chrono::steady_clock::now();
    slot += std::chrono::duration<double>(now - since).count();
    since = now;
  }

  S time = 0;
  long step = 0;
  S dt = 0;
  S dt_cfl = 0;
  long list_builds = 0;
  long reorders = 0;

  [[nodiscard]] S list_radius() const { return params.effective_radius() + params.skin_over_l0 * params.spacing; }

  [[nodiscard]] std::string where(std::size_t i) const {
    std::ostringstream m;
    m << "step " << step << ", t = " << time << " s, particle id " << particles.id[i] << " ("
      << to_string(particles.kind[i]) << ")";
    return m.str();
  }

  /// Time step: CFL on c0 (SPEC eq. 21), bounded by the velocity limit
  /// C l0 / |u|max and the viscous limit viscous_number l0^2 / nu_max.
  S compute_dt() {
    S umax2 = 0, numax = 0;
    std::size_t fastest = 0;
    const auto n = particles.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (particles.kind[i] != Kind::Fluid) continue;
      const S v2 = particles.u.col(static_cast<Eigen::Index>(i)).squaredNorm();
      if (v2 > umax2) {
        umax2 = v2;
        fastest = i;
      }
      numax = std::max(numax, nu_t[static_cast<Eigen::Index>(i)]);
    }
    S step_dt = dt_cfl;
    if (umax2 > 0) step_dt = std::min(step_dt, params.courant * params.spacing / std::sqrt(umax2));
    const S nu = params.viscosity + params.artificial_kinematic_viscosity() + numax;
    if (nu > 0) step_dt = std::min(step_dt, params.viscous_number * params.spacing * params.spacing / nu);
    if (!(step_dt >= params.min_dt_fraction * dt_cfl)) {
      std::ostringstream m;
      m << "time step collapsed: dt = " << step_dt << " s is below " << params.min_dt_fraction
        << " x the CFL step " << dt_cfl << " s at " << where(fastest) << ", |u| = " << std::sqrt(umax2) << " m/s";
      throw SimulationError(m.str());
    }
    dt = step_dt;
    return dt;
  }

  /// First particle outside the domain box or with a non-finite position,
  /// velocity or pressure; throws SimulationError naming it.
  void check_particles() const {
    const auto n = static_cast<std::ptrdiff_t>(particles.size());
    std::ptrdiff_t bad = n;
#pragma omp parallel for reduction(min : bad)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto xi = particles.x.col(i);
      bool ok = xi.allFinite() && particles.u.col(i).allFinite() && std::isfinite(particles.p[i]);
      for (int d = 0; d < D && ok; ++d) ok = xi[d] >= params.domain_lo[d] && xi[d] <= params.domain_hi[d];
      if (particles.kind[static_cast<std::size_t>(i)] == Kind::Fluid)
        for (int d = 0; d < D && ok; ++d) ok = xi[d] >= params.fluid_lo[d] && xi[d] <= params.fluid_hi[d];
      if (!ok) bad = std::min(bad, i);
    }
    if (bad == n) return;
    const auto i = static_cast<std::size_t>(bad);
    const auto xi = particles.x.col(bad);
    std::ostringstream m;
    if (!xi.allFinite() || !particles.u.col(bad).allFinite() || !std::isfinite(particles.p[bad]))
      m << "non-finite value at " << where(i) << ": x = (" << xi.transpose() << ") m, u = ("
        << particles.u.col(bad).transpose() << ") m/s, p = " << particles.p[bad] << " Pa";
    else if ((xi.array() >= params.domain_lo.array()).all() && (xi.array() <= params.domain_hi.array()).all())
      m << "fluid particle inside or behind a wall layer at " << where(i) << ": x = (" << xi.transpose()
        << ") m, the fluid region is [(" << params.fluid_lo.transpose() << "), (" << params.fluid_hi.transpose() << ")] m";
    else
      m << "particle left the domain at " << where(i) << ": x = (" << xi.transpose() << ") m, domain [("
        << params.domain_lo.transpose() << "), (" << params.domain_hi.transpose() << ")] m";
    throw SimulationError(m.str());
  }

  /// Rebuilds the neighbour list if any particle moved more than half the
  /// skin since the last build (then every pair closer than re is in it).
  void update_neighbors() {
    const auto n = static_cast<std::ptrdiff_t>(particles.size());
    bool stale = list.size() != particles.size() || params.skin_over_l0 <= 0;
    if (!stale) {
      const S limit2 = std::pow(S(0.5) * params.skin_over_l0 * params.spacing, 2);
      S worst = 0;
#pragma omp parallel for reduction(max : worst)
      for (std::ptrdiff_t i = 0; i < n; ++i) worst = std::max(worst, (particles.x.col(i) - x_at_list.col(i)).squaredNorm());
      stale = worst > limit2;
    }
    if (!stale) return;
    check_particles();
    search.build(particles.x);
    if (params.reorder_every > 0 && list_builds % params.reorder_every == 0) {
      particles.permute(search.cell_order());
      permute_workspace(search.cell_order());
      search.build(particles.x);
      ++reorders;
    }
    search.neighbor_list(particles.x, list_radius(), list);
    x_at_list = particles.x;
    ++list_builds;
  }

  /// After a restore: rebuilds the neighbour list from the positions of the
  /// last build, exactly as it was then.
  void rebuild_list_at_saved_positions() {
    search.build(x_at_list);
    search.neighbor_list(x_at_list, list_radius(), list);
  }

 private:
  void permute_workspace(const std::vector<Index>& order) {
    nu_scratch_.resize(nu_t.size());
    for (std::size_t i = 0; i < order.size(); ++i) nu_scratch_[static_cast<Eigen::Index>(i)] = nu_t[order[i]];
    nu_t.swap(nu_scratch_);
  }
  ScalarField<S> nu_scratch_;
};

}  // namespace mps::solver
