#pragma once
// The contract of a pressure scheme: the part of the time step that answers
// "what is the fluid's pressure once the particles have moved to their
// predicted positions", and "how fast does that pressure travel" (which bounds
// the time step).
//
// The integrator (integrators::FractionalStep) calls, in every step,
//   1. prediction: u* = u + dt (viscous + gravity), x* = x + dt u*,
//   2. scheme.update(state, dt)  -> P.n and P.p of every fluid particle,
//   3. boundary.update_pressure(state) -> the solid particles' pressure,
//   4. correction with the minimum-form pressure gradient.
// The variants this slot is designed for:
//  - pressure::WcMps: recount n* at x*, p from the equation of state (the
//    paper's scheme, Shakibaeinia & Jin 2010);
//  - pressure::DeltaWcMps: the number density evolved by the continuity
//    equation with a density-diffusion term (delta-SPH-like): update()
//    integrates dn/dt = -n <div u*> + D over dt and applies the EOS; P.n is
//    then state, and the checkpoint saves it;
//  - an implicit (semi-implicit MPS) scheme: update() assembles and solves a
//    pressure Poisson equation for p at x* (Koshizuka & Oka 1996), and its
//    signal speed is 0, so dt follows the flow speed alone.
// A scheme keeps no per-particle state of its own beyond the particle fields
// (P.n, P.p), so restarts stay bit-identical.

#include <concepts>
#include <string_view>

#include "mps/core/kind.hpp"
#include "mps/core/parameter.hpp"

namespace mps::pressure {

/// A pressure scheme P for the solver state St:
///  - `name`, `parameters` (described), constructible from them,
///  - `signal_speed(s)` [m/s]: the speed the time step must resolve (c0 for a
///    weakly compressible scheme, 0 for an incompressible one),
///  - `initialize(s)`: called once when the solver is built (e.g. an initial
///    pressure field), after the first neighbour list,
///  - `update(s, dt)`: P.n and P.p of every fluid particle at the predicted
///    positions and velocities (and of the solid kinds it solves for),
///  - `solves(kind)` (static, constexpr): whether update() sets the pressure
///    of particles of that kind; the boundary sets the others,
///  - optionally `max_time_step(s)` [s]: the largest step the scheme's own
///    explicit terms allow (the diffusive WC-MPS's diffusion); the
///    integrator's step is at most that,
///  - optionally `recommend(params)` (static): defaults it sets in the other
///    slots of a model's parameters (recommend_integrator below).
template <class P, class St>
concept PressureScheme = requires(P& p, const P& cp, St& s, const St& cs, typename St::S dt, Kind k) {
  { P::solves(k) } -> std::convertible_to<bool>;
  { P::name } -> std::convertible_to<std::string_view>;
  requires Described<typename P::parameters>;
  requires std::constructible_from<P, const typename P::parameters&>;
  { cp.signal_speed(cs) } -> std::convertible_to<typename St::S>;
  p.initialize(s);
  p.update(s, dt);
};

/// For a scheme's recommend(): the integrator's artificial viscosity alpha
/// and particle shifting coefficient A, where the model's integrator has them.
template <class Params>
void recommend_integrator(Params& p, double artificial_viscosity, double shifting) {
  if constexpr (requires { p.integrator.artificial_viscosity; })
    p.integrator.artificial_viscosity = artificial_viscosity;
  if constexpr (requires { p.integrator.shifting; }) p.integrator.shifting = shifting;
}

}  // namespace mps::pressure
