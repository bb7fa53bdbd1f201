#pragma once
// What every example shares: the three models (the paper's WC-MPS, the
// diffusive WC-MPS and the semi-implicit MPS, chosen with --scheme; WC-MPS
// also in single precision, --precision float), their parameters and the run
// options made into flags, and the preparation of a dam-break case.

#include <string>

#include "mps/harness/cli.hpp"
#include "mps/mps.hpp"

namespace app {

using WcModel = mps::model<2>;
using DeltaModel = mps::delta_wc_mps_model<2>;
using ImplicitModel = mps::semi_implicit_model<2>;
using WcFloatModel = mps::model<2, float>;

/// The flags of a run: the scheme, the run options, and the parameters of
/// the three models (each scheme's own ones added to the shared ones; a
/// shared flag not given takes the chosen model's default).
struct Setup {
  std::string scheme = "wc-mps";
  std::string precision = "double";
  mps::Parameters<WcModel> wc;
  mps::Parameters<WcFloatModel> wc_float;
  mps::Parameters<DeltaModel> delta;
  mps::Parameters<ImplicitModel> implicit;
  mps::harness::RunOptions o;

  explicit Setup(double spacing, mps::harness::RunOptions run) : o(std::move(run)) { wc.spacing = spacing; }

  void add_flags(CLI::App& cli) {
    mps::harness::add_run_flags(cli, o);
    cli.add_option("--scheme", scheme,
                   "pressure scheme: wc-mps (Shakibaeinia & Jin 2010: equation of state on the recounted number "
                   "density), delta-wc-mps (continuity equation with density diffusion, wall pressure extrapolated "
                   "from the fluid) or implicit-mps (Koshizuka & Oka 1996: pressure Poisson equation)")
        ->check(CLI::IsMember({"wc-mps", "delta-wc-mps", "implicit-mps"}))
        ->capture_default_str();
    cli.add_option("--precision", precision,
                   "floating-point type of the particle data and the sums: double, or float (single precision, "
                   "with --scheme wc-mps)")
        ->check(CLI::IsMember({"double", "float"}))
        ->capture_default_str();
    mps::harness::add_parameter_flags(cli, wc);
    mps::harness::add_parameter_flags(cli, delta, true);
    mps::harness::add_parameter_flags(cli, implicit, true);
    auto* alpha = cli.get_option("--alpha");
    alpha->description(alpha->get_description() + " (default " + mps::exact(delta.integrator.artificial_viscosity) +
                       " with --scheme delta-wc-mps)");
    cli.parse_complete_callback([this, &cli] {
      if (scheme == "delta-wc-mps") mps::harness::adopt_defaults(cli, wc, mps::Parameters<DeltaModel>{});
    });
  }

  /// Calls f(parameters) with the chosen scheme's parameters (the shared
  /// settings copied onto the semi-implicit model's); returns its result.
  template <class F>
  int with_scheme(F&& f) {
    if (precision == "float") {
      if (scheme != "wc-mps")
        throw mps::InvalidArgument("--precision float: single precision is built for --scheme wc-mps only, not " + scheme);
      mps::copy_shared(wc, wc_float);
      return f(wc_float);
    }
    if (scheme == "implicit-mps") {
      mps::copy_shared(wc, implicit);
      return f(implicit);
    }
    if (scheme == "delta-wc-mps") {
      mps::copy_shared(wc, delta);
      return f(delta);
    }
    return f(wc);
  }
};

/// Validates a dam-break description, checks the memory it needs, and builds
/// its particles with the case's parameters filled in.
template <class Params>
auto prepare(Params& prm, const mps::geometry::DamBreak<double>& dam) {
  dam.validate(prm.spacing);
  mps::harness::check_memory(dam.estimated_particles(prm.spacing, dam.layers_for(prm)), "--dx", prm.spacing);
  return dam.as<typename Params::S>().prepare(prm);
}

/// The solver and run harness types for a parameters type.
template <class Params>
using SimOf = mps::Solver<typename Params::model_type>;

}  // namespace app
