#pragma once
// The contract of a solid-boundary treatment. A boundary component owns
// everything about the solid particles: which kinds it adds and how many layers
// geometry builds for a kernel radius, which kinds take part in each operator,
// the pressure of its particles, the motion of moving walls, and its rule in
// the collision guard. The integrator asks; it never tests a kind itself.

#include <concepts>
#include <string_view>
#include <vector>

#include "mps/core/kind.hpp"
#include "mps/core/parameter.hpp"
#include "mps/operators/context.hpp"

namespace mps::boundary {

/// Layers of solid particles a boundary puts behind each wall face.
struct Layers {
  int wall = 1;   ///< layers of Kind::Wall, touching the fluid
  int dummy = 0;  ///< layers of Kind::Dummy behind them
  [[nodiscard]] constexpr int total() const noexcept { return wall + dummy; }
};

/// The sums of the time step in which neighbours of some kinds may be left out.
enum class Use {
  number_density,        ///< n_i of the pressure schemes
  viscosity,             ///< the viscous Laplacian (molecular + eddy viscosity)
  artificial_viscosity,  ///< the artificial viscosity's Laplacian
  velocity_gradient,     ///< the SPS model's velocity gradient
  pressure_gradient,     ///< the pressure gradient and its minimum p_hat
  collision,             ///< the collision guard
  pressure_poisson,      ///< the Laplacian of a pressure Poisson equation (semi-implicit schemes)
  continuity,            ///< the velocity divergence of a continuity equation (diffusive WC-MPS)
};

/// A boundary handler B for the solver state St:
///  - `name`, `parameters` (described), constructible from them,
///  - `layers(re, l0)`: the Layers geometry builds for an effective radius re,
///  - `kinds`: the solid kinds it uses (a range of Kind),
///  - `takes_part(use, kind)`: whether a neighbour of that kind enters a sum,
///  - `collision_share(kind)`: the part of a closing velocity a fluid particle
///    gives up against a neighbour of that kind (1: the neighbour takes none),
///  - `prescribe_motion(s)`: velocities of moving solid particles at s.time,
///  - `advance(s, dt)`: moves them,
///  - `update_pressure(s)`: pressure (and number density) of those of its
///    particles whose pressure the scheme does not solve for
///    (St::pressure_type::solves(kind) false), once the scheme has run.
template <class B, class St>
concept BoundaryHandler = requires(const B& b, St& s, typename St::S dt, Kind k) {
  { B::name } -> std::convertible_to<std::string_view>;
  requires Described<typename B::parameters>;
  requires std::constructible_from<B, const typename B::parameters&>;
  { B::layers(dt, dt) } -> std::same_as<Layers>;
  { B::kinds.size() } -> std::convertible_to<std::size_t>;
  { B::takes_part(Use::number_density, k) } -> std::convertible_to<bool>;
  { B::collision_share(k) } -> std::convertible_to<double>;
  b.prescribe_motion(s);
  b.advance(s, dt);
  b.update_pressure(s);
};

/// The neighbours that take part in `U` under boundary B, as an operator filter.
template <class B, Use U>
[[nodiscard]] auto participants(const std::vector<Kind>& kind) {
  return operators::ByKind{kind, [](Kind k) { return B::takes_part(U, k); }};
}

/// The fluid particles, as an operator filter (the targets of most passes).
[[nodiscard]] inline auto fluid(const std::vector<Kind>& kind) {
  return operators::ByKind{kind, [](Kind k) { return k == Kind::Fluid; }};
}

}  // namespace mps::boundary
