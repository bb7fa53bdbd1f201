#pragma once
// What every example shares: the model, its parameters and run options made
// into flags, and the main() wrapper with the exit codes of mps::harness.

#include "mps/harness/cli.hpp"
#include "mps/mps.hpp"

namespace app {

using Model = mps::model<2>;
using Params = mps::Parameters<Model>;
using Sim = mps::Solver<Model>;
using Run = mps::harness::Run<Sim>;

/// The flags of the run (--out, --end-time, ...) and of every parameter of the model.
inline void add_flags(CLI::App& cli, Params& prm, mps::harness::RunOptions& o) {
  mps::harness::add_run_flags(cli, o);
  mps::harness::add_parameter_flags(cli, prm);
}

/// Validates a dam-break description, checks the memory it needs, and builds
/// its particles with the case's parameters filled in.
inline mps::Particles<2> prepare(Params& prm, const mps::geometry::DamBreak<double>& dam) {
  dam.validate(prm.spacing);
  mps::harness::check_memory(dam.estimated_particles(prm.spacing, dam.layers_for(prm)), "--dx", prm.spacing);
  return dam.prepare(prm);
}

}  // namespace app
