#pragma once
// A model names the components a solver is composed of, one per slot. Derive
// from mps::model<D, S> and override only the slots you change:
//
//   struct WithKoshizukaKernel : mps::model<2> {
//     using kernel = mps::kernels::Koshizuka<double>;
//   };
//   mps::Solver<WithKoshizukaKernel> sim(particles, params);
//
// Every slot is checked against its concept when the solver is instantiated
// (the static_assert names the slot and the concept).

#include "mps/boundary/fluid_extrapolated.hpp"
#include "mps/boundary/wall_and_dummy.hpp"
#include "mps/eos/tait.hpp"
#include "mps/free_surface/beta_test.hpp"
#include "mps/integrators/fractional_step.hpp"
#include "mps/kernels/cubic.hpp"
#include "mps/neighbors/verlet.hpp"
#include "mps/pressure/delta_wc_mps.hpp"
#include "mps/pressure/semi_implicit.hpp"
#include "mps/pressure/wc_mps.hpp"
#include "mps/turbulence/sps_smagorinsky.hpp"

namespace mps {

template <int D, std::floating_point S = double>
  requires Dimension<D>
struct model {
  static constexpr int dimension = D;
  using scalar = S;
  using kernel = kernels::Cubic<S>;                   ///< weight function
  using eos = eos::Tait<7, S>;                        ///< equation of state
  using boundary = boundary::WallAndDummy;            ///< solid walls
  using free_surface = free_surface::BetaTest<S>;     ///< free-surface test
  using turbulence = turbulence::SpsSmagorinsky;      ///< eddy viscosity
  using pressure = pressure::WcMps;                   ///< pressure scheme
  using integrator = integrators::FractionalStep;     ///< time step
  using neighbors = neighbors::VerletCellList<D, S>;  ///< neighbour list
};

/// The default model with the semi-implicit (pressure Poisson) scheme.
template <int D, std::floating_point S = double>
  requires Dimension<D>
struct semi_implicit_model : model<D, S> {
  using pressure = pressure::SemiImplicit;
};

/// The default model with the diffusive WC-MPS scheme and the wall pressure
/// extrapolated from the fluid (pressure::DeltaWcMps, boundary::FluidExtrapolated).
template <int D, std::floating_point S = double>
  requires Dimension<D>
struct delta_wc_mps_model : model<D, S> {
  using pressure = pressure::DeltaWcMps;
  using boundary = boundary::FluidExtrapolated;
};

}  // namespace mps
