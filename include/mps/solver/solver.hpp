#pragma once
// The WC-MPS solver: composes the components a model names, validates the
// parameters once, owns the time loop and calls observers on a schedule.
//
//   mps::Solver<mps::model<2>> sim(particles, params);
//   sim.every(0.01, [](const auto& s) { /* write a frame, a probe row */ });
//   sim.run_until(1.0);
//
// step() stays public for users who drive the loop themselves.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "mps/core/concepts.hpp"
#include "mps/io/checkpoint.hpp"
#include "mps/solver/model.hpp"
#include "mps/solver/state.hpp"

namespace mps {

template <class Model>
class Solver {
 public:
  static constexpr int D = Model::dimension;
  using S = typename Model::scalar;
  using model_type = Model;
  using state_type = solver::State<Model>;
  using Observer = std::function<void(const Solver&)>;

  static_assert(Dimension<D>, "Model::dimension must be 2 or 3");
  static_assert(Kernel<typename Model::kernel>, "Model::kernel must satisfy mps::Kernel (see core/concepts.hpp)");
  static_assert(std::same_as<typename Model::kernel::scalar, S>, "Model::kernel must use the model's scalar type");
  static_assert(EquationOfState<typename Model::eos>, "Model::eos must satisfy mps::EquationOfState");
  static_assert(FreeSurfaceTest<typename Model::free_surface, S>, "Model::free_surface must satisfy mps::FreeSurfaceTest");
  static_assert(TurbulenceModel<typename Model::turbulence>, "Model::turbulence must satisfy mps::TurbulenceModel");
  static_assert(BoundaryHandler<typename Model::boundary>, "Model::boundary must satisfy mps::BoundaryHandler");
  static_assert(NeighborSearch<typename Model::neighbors, D, S>, "Model::neighbors must satisfy mps::NeighborSearch");
  static_assert(requires(const typename Model::integrator& i, state_type& st) { i.step(st); },
                "Model::integrator must provide step(State&)");

  Solver(Particles<D, S> particles, solver::Parameters<D, S> params,
         std::vector<boundary::MovingWall<D, S>> moving_walls = {})
      : state_(prepare(std::move(particles), params, moving_walls), params_, moving_walls) {
    state_.update_neighbors();
    initial_fluid_ = state_.particles.count(Kind::Fluid);
  }

  /// Advances one time step.
  void step() {
    const auto t0 = std::chrono::steady_clock::now();
    integrator_.step(state_);
    auto t1 = std::chrono::steady_clock::now();
    state_.check_particles();
    state_type::lap(state_.pass_seconds.checks, t1);
    wall_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  /// Calls `f` now (if not yet called for this time) and every `interval`
  /// seconds of simulated time: at the first step that reaches each multiple
  /// of `interval`. interval = 0 calls it after every step.
  void every(S interval, Observer f) {
    if (!(interval >= 0) || !std::isfinite(interval))
      throw InvalidArgument("Solver::every: interval must be finite and >= 0 s");
    // An observer added after a restart does not fire again for the time the
    // original run already reported.
    observers_.push_back({interval, state_.time > 0 && interval > 0 ? due(interval) : 0, std::move(f)});
  }

  /// Writes the full state to a checkpoint file (atomically).
  void save_checkpoint(const std::filesystem::path& path) const { io::write_checkpoint(path, state_); }

  /// Resumes from a checkpoint written by a run of the same case and
  /// parameters; the run then continues bit-identically (same thread count).
  /// Call before adding observers.
  void restore(const std::filesystem::path& path) {
    io::read_checkpoint(path, state_);
    for (auto& o : observers_) o.calls = o.interval > 0 ? due(o.interval) : 0;
  }

  /// Runs until time >= end_time, calling the observers on their schedule.
  void run_until(S end_time) {
    if (!(end_time >= state_.time) || !std::isfinite(end_time)) {
      std::ostringstream m;
      m << "Solver::run_until: end time " << end_time << " s is before the current time " << state_.time << " s";
      throw InvalidArgument(m.str());
    }
    end_time_ = end_time;
    notify();
    const S eps = S(1e-12) * std::max(S(1), end_time);
    while (state_.time < end_time - eps) {
      step();
      notify();
    }
  }

  [[nodiscard]] const Particles<D, S>& particles() const noexcept { return state_.particles; }
  [[nodiscard]] const state_type& state() const noexcept { return state_; }
  [[nodiscard]] state_type& state() noexcept { return state_; }
  [[nodiscard]] const solver::Parameters<D, S>& parameters() const noexcept { return params_; }
  [[nodiscard]] S time() const noexcept { return state_.time; }
  [[nodiscard]] long steps() const noexcept { return state_.step; }
  [[nodiscard]] S dt() const noexcept { return state_.dt; }
  [[nodiscard]] S end_time() const noexcept { return end_time_; }
  [[nodiscard]] const kernels::Reference<S>& reference() const noexcept { return state_.reference; }
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  [[nodiscard]] std::size_t initial_fluid_count() const noexcept { return initial_fluid_; }
  /// Wall-clock seconds spent in step().
  [[nodiscard]] double wall_seconds() const noexcept { return wall_seconds_; }
  [[nodiscard]] double particle_steps_per_second() const noexcept {
    return wall_seconds_ > 0 ? double(state_.particles.size()) * double(state_.step) / wall_seconds_ : 0.0;
  }

 private:
  struct Scheduled {
    S interval;
    long calls;
    Observer f;
  };

  // Validates once, before any allocation that depends on the parameters.
  Particles<D, S>&& prepare(Particles<D, S>&& p, const solver::Parameters<D, S>& prm,
                            const std::vector<boundary::MovingWall<D, S>>& walls) {
    params_ = prm;
    warnings_ = params_.validate();
    for (const auto& w : warnings_) std::cerr << w << '\n';
    if (p.count(Kind::Fluid) == 0) throw InvalidArgument("particles: the fluid set is empty; add fluid particles");
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.motion[i] > walls.size()) {
        std::ostringstream m;
        m << "particles: particle id " << p.id[i] << " follows moving wall " << int(p.motion[i])
          << " but only " << walls.size() << " moving walls were given";
        throw InvalidArgument(m.str());
      }
    bool unset = false;
    for (int d = 0; d < D; ++d) unset = unset || !std::isfinite(params_.domain_lo[d]) || !std::isfinite(params_.domain_hi[d]);
    if (unset) {
      // Default domain: the particles' bounding box, with its own height again
      // above it for splashes.
      params_.domain_lo = p.x.rowwise().minCoeff();
      params_.domain_hi = p.x.rowwise().maxCoeff();
      params_.domain_hi[D - 1] += params_.domain_hi[D - 1] - params_.domain_lo[D - 1];
    }
    for (int d = 0; d < D; ++d)
      if (!(params_.domain_hi[d] > params_.domain_lo[d])) throw InvalidArgument("parameter domain: need domain_lo < domain_hi on every axis");
    return std::move(p);
  }

  // Index (1-based) of the latest multiple of `interval` at or before now.
  [[nodiscard]] long due(S interval) const {
    return static_cast<long>(std::floor(state_.time / interval * (1 + S(1e-12)))) + 1;
  }

  void notify() {
    for (auto& o : observers_) {
      if (o.interval == 0) {
        o.f(*this);
        continue;
      }
      const long d = due(o.interval);
      if (o.calls < d) {
        o.f(*this);
        o.calls = d;
      }
    }
  }

  solver::Parameters<D, S> params_;
  std::vector<std::string> warnings_;
  state_type state_;
  typename Model::integrator integrator_{};
  std::vector<Scheduled> observers_;
  std::size_t initial_fluid_ = 0;
  double wall_seconds_ = 0;
  S end_time_ = 0;
};

}  // namespace mps
