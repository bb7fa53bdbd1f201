#pragma once
// Everything a time step reads and writes: the particles, the composed
// components (small values), the reference quantities, the moving walls and
// the per-particle workspace. Owned by the Solver; components get it by
// reference. The rules live with the components: the time step with the
// integrator, the neighbour-skin policy with the neighbour provider, the
// particle checks in check_particles() below.

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "mps/boundary/moving_wall.hpp"
#include "mps/core/error.hpp"
#include "mps/core/particles.hpp"
#include "mps/kernels/reference.hpp"
#include "mps/operators/context.hpp"
#include "mps/parameters.hpp"

namespace mps {

template <class Model>
struct State {
  static constexpr int D = Model::dimension;
  using S = typename Model::scalar;
  using model_type = Model;
  using kernel_type = typename Model::kernel;
  using eos_type = typename Model::eos;
  using boundary_type = typename Model::boundary;
  using free_surface_type = typename Model::free_surface;
  using turbulence_type = typename Model::turbulence;
  using pressure_type = typename Model::pressure;
  using neighbors_type = typename Model::neighbors;
  using context_type = operators::Context<D, S, kernel_type>;

  State(Particles<D, S> p, const Parameters<Model>& prm, std::vector<mps::boundary::MovingWall<D, S>> walls)
      : particles(std::move(p)),
        params(prm),
        kernel(prm.effective_radius()),
        eos(prm.eos),
        boundary(prm.boundary),
        free_surface(prm.free_surface),
        turbulence(prm.turbulence),
        pressure(prm.pressure),
        reference(kernels::lattice_reference<D>(kernel, prm.spacing)),
        neighbors(prm.neighbors, prm.domain_lo, prm.domain_hi, prm.effective_radius(), prm.spacing),
        moving_walls(std::move(walls)) {
    const auto n = static_cast<Eigen::Index>(particles.size());
    nu_t = ScalarField<S>::Zero(n);
    dn = ScalarField<S>::Zero(n);
    work = VecField<D, S>::Zero(D, n);
  }

  Particles<D, S> particles;
  Parameters<Model> params;
  kernel_type kernel;
  eos_type eos;
  boundary_type boundary;
  free_surface_type free_surface;
  turbulence_type turbulence;
  pressure_type pressure;
  kernels::Reference<S> reference;
  neighbors_type neighbors;
  std::vector<mps::boundary::MovingWall<D, S>> moving_walls;

  ScalarField<S> nu_t;  ///< eddy viscosity [m^2/s]
  /// Number-density offset a pressure scheme carries from step to step (the
  /// semi-implicit scheme's density diffusion; zero for the others) [-]
  ScalarField<S> dn;
  VecField<D, S> work;  ///< per-particle vector workspace (accelerations, corrections)
  /// The particle shifting's displacement in the step under way [m]; sized by
  /// an integrator that shifts, empty otherwise.
  VecField<D, S> shift;
  /// Per-particle scalar workspace (the shifting's recounted number density);
  /// its contents do not outlive a step.
  ScalarField<S> scratch;
  /// Per-thread workspace of the integrator: (i, j) index pairs, flattened.
  std::vector<std::vector<Index>> close_pairs;

  S time = 0;  ///< [s]
  long step = 0;
  S dt = 0;  ///< last time step [s]

  /// Fluid particles taken out of the run after going over the top of a wall
  /// (Parameters::remove_spilled; remove_spilled() below), and the time of
  /// the first [s] (NaN: none yet).
  std::size_t spilled = 0;
  S first_spill_time = std::numeric_limits<S>::quiet_NaN();

  /// Wall-clock seconds spent in each pass of the step, summed over the run.
  struct PassSeconds {
    double neighbors = 0, prediction = 0, pressure = 0, correction = 0, collision = 0, checks = 0;
  } pass_seconds;

  /// Adds the time since `since` to `slot` and restarts the clock.
  static void lap(double& slot, std::chrono::steady_clock::time_point& since) {
    const auto now = std::chrono::steady_clock::now();
    slot += std::chrono::duration<double>(now - since).count();
    since = now;
  }

  /// What the operators work on: positions, the neighbour list, the kernel, n0 and lambda.
  [[nodiscard]] context_type context() const {
    return {particles.x, neighbors.list(), kernel, reference.n0, reference.lambda};
  }

  /// Applies one permutation (new i = old order[i]) to the particles and to
  /// every per-particle field that outlives a step (nu_t, dn).
  void permute(const std::vector<Index>& order) {
    if (order.size() != particles.size())
      throw InvalidArgument("State::permute: permutation size differs from particle count");
    keep(order);
  }

  /// Keeps the particles `order` names (new i = old order[i]) in the
  /// particles and every per-particle field, and drops the others. The neighbour list is then stale: rebuild it before it is read.
  void keep(const std::vector<Index>& order) {
    particles.select(order);
    const auto n = static_cast<Eigen::Index>(order.size());
    for (ScalarField<S>* f : {&nu_t, &dn}) {
      nu_scratch_.resize(n);
      for (std::size_t i = 0; i < order.size(); ++i) nu_scratch_[static_cast<Eigen::Index>(i)] = (*f)[order[i]];
      f->swap(nu_scratch_);
    }
    if (work.cols() != n) work.resize(D, n);  // workspaces: their contents do not outlive a step
    if (shift.cols() > 0 && shift.cols() != n) shift.resize(D, n);
    if (scratch.size() > 0 && scratch.size() != n) scratch.resize(n);
  }

  /// "step N, t = T s, particle id I (kind)" for messages.
  [[nodiscard]] std::string where(std::size_t i) const {
    std::ostringstream m;
    m << "step " << step << ", t = " << time << " s, particle id " << particles.id[i] << " ("
      << to_string(particles.kind[i]) << ")";
    return m.str();
  }

 private:
  ScalarField<S> nu_scratch_;
};

/// Whether fluid at x has gone over the top of a wall: inside the domain box,
/// outside the fluid region (beyond a wall's first layer) and above the walls'
/// top. False for a non-finite x.
template <class X, class Prm>
[[nodiscard]] bool over_wall_top(const X& x, const Prm& prm) {
  const bool in_domain = (x.array() >= prm.domain_lo.array()).all() && (x.array() <= prm.domain_hi.array()).all();
  const bool in_fluid = (x.array() >= prm.fluid_lo.array()).all() && (x.array() <= prm.fluid_hi.array()).all();
  return in_domain && !in_fluid && x[x.size() - 1] > prm.wall_top;
}

/// Throws SimulationError naming the first particle outside the domain box,
/// fluid outside the fluid region (inside or behind a wall layer, or over a
/// wall's top unless Parameters::remove_spilled), or with a non-finite
/// position, velocity or pressure.
template <class Model>
void check_particles(const State<Model>& s) {
  constexpr int D = Model::dimension;
  const auto& P = s.particles;
  const auto& prm = s.params;
  const auto n = static_cast<std::ptrdiff_t>(P.size());
  std::ptrdiff_t bad = n;
#pragma omp parallel for reduction(min : bad)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto xi = P.x.col(i);
    bool ok = xi.allFinite() && P.u.col(i).allFinite() && std::isfinite(P.p[i]);
    for (int d = 0; d < D && ok; ++d) ok = xi[d] >= prm.domain_lo[d] && xi[d] <= prm.domain_hi[d];
    if (ok && P.kind[static_cast<std::size_t>(i)] == Kind::Fluid) {
      bool inside = true;
      for (int d = 0; d < D && inside; ++d) inside = xi[d] >= prm.fluid_lo[d] && xi[d] <= prm.fluid_hi[d];
      // Spray over a wall's top that the run removes (at the end of the step) is no error.
      ok = inside || (prm.remove_spilled && over_wall_top(xi, prm));
    }
    if (!ok) bad = std::min(bad, i);
  }
  if (bad == n) return;
  const auto i = static_cast<std::size_t>(bad);
  const auto xi = P.x.col(bad);
  const bool in_domain = (xi.array() >= prm.domain_lo.array()).all() && (xi.array() <= prm.domain_hi.array()).all();
  std::ostringstream m;
  if (!xi.allFinite() || !P.u.col(bad).allFinite() || !std::isfinite(P.p[bad]))
    m << "non-finite value at " << s.where(i) << ": x = (" << xi.transpose() << ") m, u = (" << P.u.col(bad).transpose()
      << ") m/s, p = " << P.p[bad] << " Pa";
  else if (over_wall_top(xi, prm))
    m << "fluid particle went over the top of a wall at " << s.where(i) << ": x = (" << xi.transpose()
      << ") m, beyond the fluid region [(" << prm.fluid_lo.transpose() << "), (" << prm.fluid_hi.transpose()
      << ")] m above the walls' top at " << prm.wall_top
      << " m (higher walls keep such spray in the tank; remove_spilled, --remove-spilled, takes it out of the run, "
         "counted)";
  else if (in_domain)
    m << "fluid particle inside or behind a wall layer at " << s.where(i) << ": x = (" << xi.transpose()
      << ") m, the fluid region is [(" << prm.fluid_lo.transpose() << "), (" << prm.fluid_hi.transpose() << ")] m";
  else
    m << "particle left the domain at " << s.where(i) << ": x = (" << xi.transpose() << ") m, domain [("
      << prm.domain_lo.transpose() << "), (" << prm.domain_hi.transpose() << ")] m";
  throw SimulationError(m.str());
}

/// Takes out of the run the fluid particles that went over the top of a wall
/// (over_wall_top): spray that leaves a tank open at the top, as water leaves
/// the experiment's. Counts them in s.spilled (and the time of the first in
/// s.first_spill_time), then checks the particles that remain and rebuilds the
/// neighbour list, whose indices the removal changed. Returns how many it
/// removed. A particle over the top stays in the run as long as it is inside
/// the fluid region (above the water, between the walls' inner faces).
template <class Model>
std::size_t remove_spilled(State<Model>& s) {
  const auto& P = s.particles;
  const auto n = static_cast<std::ptrdiff_t>(P.size());
  const auto spilled = [&](std::ptrdiff_t i) {
    return P.kind[static_cast<std::size_t>(i)] == Kind::Fluid && over_wall_top(P.x.col(i), s.params);
  };
  std::size_t found = 0;
#pragma omp parallel for reduction(+ : found)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (spilled(i)) ++found;
  if (found == 0) return 0;
  std::vector<Index> order;
  order.reserve(P.size() - found);
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (!spilled(i)) order.push_back(static_cast<Index>(i));
  s.keep(order);
  if (s.spilled == 0) s.first_spill_time = s.time;
  s.spilled += found;
  check_particles(s);
  s.neighbors.rebuild(s.particles.x, [&](const std::vector<Index>& o) { s.permute(o); });
  return found;
}

/// Rebuilds the neighbour list when the provider finds it stale, after
/// checking the particles (a particle outside the domain is reported as a
/// simulation error, not as an error of the search).
template <class Model>
void refresh_neighbors(State<Model>& s) {
  if (!s.neighbors.stale(s.particles.x)) return;
  check_particles(s);
  s.neighbors.rebuild(s.particles.x, [&](const std::vector<Index>& order) { s.permute(order); });
}

}  // namespace mps
