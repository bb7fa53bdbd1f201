#pragma once
// What every example shares: the three models (the paper's WC-MPS, the
// diffusive WC-MPS and the semi-implicit MPS, chosen with --scheme; WC-MPS
// also in single precision, --precision float) in 2D or 3D, their parameters
// and the run options made into flags, and the preparation of a dam-break case.

#include <string>

#include "mps/harness/cli.hpp"
#include "mps/mps.hpp"

namespace app {

/// The flags of a run in D dimensions: the scheme, the run options, and the
/// parameters of the three models (each scheme's own ones added to the shared
/// ones; a shared flag not given takes the chosen model's default).
template <int D>
struct BasicSetup {
  using WcModel = mps::model<D>;
  using DeltaModel = mps::delta_wc_mps_model<D>;
  using ImplicitModel = mps::semi_implicit_model<D>;
  using WcFloatModel = mps::model<D, float>;

  std::string scheme = "wc-mps";
  std::string precision = "double";
  mps::Parameters<WcModel> wc;
  mps::Parameters<WcFloatModel> wc_float;
  mps::Parameters<DeltaModel> delta;
  mps::Parameters<ImplicitModel> implicit;
  mps::harness::RunOptions o;

  explicit BasicSetup(double spacing, mps::harness::RunOptions run) : o(std::move(run)) { wc.spacing = spacing; }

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
                       " with --scheme delta-wc-mps, " + mps::exact(implicit.integrator.artificial_viscosity) +
                       " with implicit-mps)");
    cli.parse_complete_callback([this, &cli] {
      if (scheme == "delta-wc-mps") mps::harness::adopt_defaults(cli, wc, mps::Parameters<DeltaModel>{});
      if (scheme == "implicit-mps") mps::harness::adopt_defaults(cli, wc, mps::Parameters<ImplicitModel>{});
    });
  }

  /// The same settings for the models in E dimensions (the general
  /// dam_break's 3D tank, whose flags are parsed into the 2D setup): the
  /// scheme, the precision, the run options and every described parameter of
  /// each model, except that a flag not given keeps E dimensions' default where
  /// it differs (the 3D collision distance; config.toml records it).
  /// Gravity keeps E dimensions' default (the last axis vertical).
  template <int E>
  [[nodiscard]] BasicSetup<E> in_dimensions(CLI::App& cli) const {
    BasicSetup<E> s(double(wc.spacing), o);
    s.scheme = scheme;
    s.precision = precision;
    mps::harness::copy_settings(cli, wc, s.wc);
    mps::harness::copy_settings(cli, wc_float, s.wc_float);
    mps::harness::copy_settings(cli, delta, s.delta);
    mps::harness::copy_settings(cli, implicit, s.implicit);
    mps::harness::retake_config(cli);
    return s;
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

using Setup = BasicSetup<2>;
using Setup3 = BasicSetup<3>;

/// Validates a dam-break description (2D DamBreak or 3D BoxTank), checks the memory it needs, and builds
/// its particles with the case's parameters filled in.
template <class Params, class Geometry>
  requires requires(const Geometry& g, Params& p) { g.template as<typename Params::S>().prepare(p); }
auto prepare(Params& prm, const Geometry& dam) {
  dam.validate(prm.spacing);
  mps::harness::check_memory(dam.estimated_particles(prm.spacing, dam.layers_for(prm)), "--dx", prm.spacing, Params::D);
  return dam.template as<typename Params::S>().prepare(prm);
}

/// The solver and run harness types for a parameters type.
template <class Params>
using SimOf = mps::Solver<typename Params::model_type>;

}  // namespace app
