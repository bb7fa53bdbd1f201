// The flags of BasicSetup (case.hpp), compiled once for every example: adding
// them instantiates the parameter descriptions of all eight models.

#include "common/case.hpp"

namespace app {

template <int D>
void BasicSetup<D>::add_flags(CLI::App& cli) {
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
  mps::harness::note_other_defaults(cli, wc, delta, "--scheme delta-wc-mps");
  mps::harness::note_other_defaults(cli, wc, implicit, "--scheme implicit-mps");
  cli.parse_complete_callback([this, &cli] {
    if (scheme == "delta-wc-mps") mps::harness::adopt_defaults(cli, wc, mps::Parameters<DeltaModel>{});
    if (scheme == "implicit-mps") mps::harness::adopt_defaults(cli, wc, mps::Parameters<ImplicitModel>{});
  });
}

template <int D>
template <int E>
BasicSetup<E> BasicSetup<D>::in_dimensions(CLI::App& cli) const {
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

template struct BasicSetup<2>;
template struct BasicSetup<3>;
template BasicSetup<3> BasicSetup<2>::in_dimensions<3>(CLI::App&) const;

}  // namespace app
