#pragma once
// What every example shares: the two models (the paper's WC-MPS and the
// semi-implicit MPS, chosen with --scheme), their parameters and the run
// options made into flags, and the preparation of a dam-break case.

#include <string>

#include "mps/harness/cli.hpp"
#include "mps/mps.hpp"

namespace app {

using WcModel = mps::model<2>;
using ImplicitModel = mps::semi_implicit_model<2>;

/// The flags of a run: the scheme, the run options, and the parameters of
/// both models (the semi-implicit scheme's own ones added to the shared ones).
struct Setup {
  std::string scheme = "wc-mps";
  mps::Parameters<WcModel> wc;
  mps::Parameters<ImplicitModel> implicit;
  mps::harness::RunOptions o;

  explicit Setup(double spacing, mps::harness::RunOptions run) : o(std::move(run)) { wc.spacing = spacing; }

  void add_flags(CLI::App& cli) {
    mps::harness::add_run_flags(cli, o);
    cli.add_option("--scheme", scheme,
                   "pressure scheme: wc-mps (Shakibaeinia & Jin 2010: equation of state) or implicit-mps "
                   "(Koshizuka & Oka 1996: pressure Poisson equation)")
        ->check(CLI::IsMember({"wc-mps", "implicit-mps"}))
        ->capture_default_str();
    mps::harness::add_parameter_flags(cli, wc);
    mps::harness::add_parameter_flags(cli, implicit, true);
  }

  /// Calls f(parameters) with the chosen scheme's parameters (the shared
  /// settings copied onto the semi-implicit model's); returns its result.
  template <class F>
  int with_scheme(F&& f) {
    if (scheme == "implicit-mps") {
      mps::copy_shared(wc, implicit);
      return f(implicit);
    }
    return f(wc);
  }
};

/// Validates a dam-break description, checks the memory it needs, and builds
/// its particles with the case's parameters filled in.
template <class Params>
mps::Particles<2> prepare(Params& prm, const mps::geometry::DamBreak<double>& dam) {
  dam.validate(prm.spacing);
  mps::harness::check_memory(dam.estimated_particles(prm.spacing, dam.layers_for(prm)), "--dx", prm.spacing);
  return dam.prepare(prm);
}

/// The solver and run harness types for a parameters type.
template <class Params>
using SimOf = mps::Solver<typename Params::model_type>;

}  // namespace app
