#pragma once
// Umbrella header: the whole library except mps/harness/cli.hpp (which needs CLI11).

#include "mps/version.hpp"

#include "mps/core/error.hpp"
#include "mps/core/kind.hpp"
#include "mps/core/parameter.hpp"
#include "mps/core/particles.hpp"
#include "mps/core/vec.hpp"

#include "mps/kernels/concept.hpp"
#include "mps/kernels/cubic.hpp"
#include "mps/kernels/koshizuka.hpp"
#include "mps/kernels/reference.hpp"

#include "mps/neighbors/brute_force.hpp"
#include "mps/neighbors/cell_list.hpp"
#include "mps/neighbors/concept.hpp"
#include "mps/neighbors/verlet.hpp"

#include "mps/operators/context.hpp"
#include "mps/operators/divergence.hpp"
#include "mps/operators/gradient.hpp"
#include "mps/operators/laplacian.hpp"
#include "mps/operators/linear_fit.hpp"
#include "mps/operators/number_density.hpp"

#include "mps/eos/concept.hpp"
#include "mps/eos/linear.hpp"
#include "mps/eos/sound_speed.hpp"
#include "mps/eos/tait.hpp"

#include "mps/boundary/concept.hpp"
#include "mps/boundary/fluid_extrapolated.hpp"
#include "mps/boundary/moving_wall.hpp"
#include "mps/boundary/wall_and_dummy.hpp"
#include "mps/free_surface/beta_test.hpp"
#include "mps/free_surface/concept.hpp"
#include "mps/turbulence/concept.hpp"
#include "mps/turbulence/none.hpp"
#include "mps/turbulence/sps_smagorinsky.hpp"
#include "mps/pressure/concept.hpp"
#include "mps/pressure/delta_wc_mps.hpp"
#include "mps/pressure/semi_implicit.hpp"
#include "mps/pressure/wc_mps.hpp"
#include "mps/integrators/concept.hpp"
#include "mps/integrators/fractional_step.hpp"

#include "mps/geometry/box_tank.hpp"
#include "mps/geometry/dam_break.hpp"
#include "mps/geometry/domain.hpp"
#include "mps/geometry/lattice.hpp"
#include "mps/geometry/prepare.hpp"

#include "mps/model.hpp"
#include "mps/parameters.hpp"
#include "mps/solver.hpp"
#include "mps/state.hpp"

#include "mps/io/checkpoint.hpp"
#include "mps/io/csv.hpp"
#include "mps/io/json.hpp"
#include "mps/io/progress.hpp"
#include "mps/io/vtu.hpp"

#include "mps/probes/mean_pressure.hpp"
#include "mps/probes/pressure_sensor.hpp"
#include "mps/probes/surge_front.hpp"
#include "mps/probes/water_level.hpp"

#include "mps/harness/run.hpp"
