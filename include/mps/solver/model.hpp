#pragma once
// A model names the components a solver is composed of. Derive from
// mps::model<D, S> and override only the slots you change:
//
//   struct WithKoshizukaKernel : mps::model<2> {
//     using kernel = mps::kernels::Koshizuka<double>;
//   };
//   mps::Solver<WithKoshizukaKernel> sim(particles, params);
//
// Every slot is checked against its concept when the solver is instantiated.

#include "mps/boundary/wall_and_dummy.hpp"
#include "mps/eos/tait.hpp"
#include "mps/free_surface/beta_test.hpp"
#include "mps/integrators/wc_mps.hpp"
#include "mps/kernels/cubic.hpp"
#include "mps/neighbors/cell_list.hpp"
#include "mps/turbulence/sps_smagorinsky.hpp"

namespace mps {

template <int D, std::floating_point S = double>
  requires Dimension<D>
struct model {
  static constexpr int dimension = D;
  using scalar = S;
  using kernel = kernels::Cubic<S>;
  using eos = eos::Tait<7, S>;
  using boundary = boundary::WallAndDummy;
  using free_surface = free_surface::BetaTest<S>;
  using turbulence = turbulence::SpsSmagorinsky;
  using integrator = integrators::WcMps;
  using neighbors = neighbors::CellList<D, S>;
};

}  // namespace mps
