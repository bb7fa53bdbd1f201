#pragma once
// Umbrella header: the whole library.

#include "mps/version.hpp"

#include "mps/core/concepts.hpp"
#include "mps/core/error.hpp"
#include "mps/core/kind.hpp"
#include "mps/core/particles.hpp"
#include "mps/core/vec.hpp"

#include "mps/kernels/cubic.hpp"
#include "mps/kernels/koshizuka.hpp"
#include "mps/kernels/reference.hpp"

#include "mps/neighbors/brute_force.hpp"
#include "mps/neighbors/cell_list.hpp"

#include "mps/operators/divergence.hpp"
#include "mps/operators/gradient.hpp"
#include "mps/operators/laplacian.hpp"
#include "mps/operators/number_density.hpp"

#include "mps/eos/linear.hpp"
#include "mps/eos/sound_speed.hpp"
#include "mps/eos/tait.hpp"

#include "mps/boundary/wall_and_dummy.hpp"
#include "mps/free_surface/beta_test.hpp"
#include "mps/turbulence/none.hpp"
#include "mps/turbulence/sps_smagorinsky.hpp"
#include "mps/integrators/wc_mps.hpp"

#include "mps/geometry/dam_break.hpp"
#include "mps/geometry/lattice.hpp"

#include "mps/solver/model.hpp"
#include "mps/solver/parameters.hpp"
#include "mps/solver/solver.hpp"

#include "mps/io/csv.hpp"
#include "mps/io/json.hpp"
#include "mps/io/progress.hpp"
#include "mps/io/vtu.hpp"

#include "mps/probes/mean_pressure.hpp"
#include "mps/probes/surge_front.hpp"
#include "mps/probes/water_level.hpp"
