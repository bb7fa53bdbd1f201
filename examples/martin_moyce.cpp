// Martin & Moyce (1952) dam break on a dry bed: a water column a wide and
// n^2 a high collapses against nothing; the flagship validation case.
//
//   martin_moyce --out out/martin_moyce --n2 2 --dx 0.0028575 [--scheme implicit-mps]
//
// probes.csv: t_s, front_m (surge front from the upstream wall's inner face),
// column_height_m (water height at the upstream wall), plus the
// non-dimensional T = t sqrt(n^2 g/a), Z = front/a, tau = t sqrt(g/a),
// H = height/(n^2 a) of Martin & Moyce's tables.
// Front: mps::probes::surge_front (droplets beyond a gap > 2 l0 ignored).
// Column height: mps::probes::water_level in the strip 0 <= x < 2 l0.

#include <cmath>

#include "common/case.hpp"

int main(int argc, char** argv) {
  CLI::App cli("mps martin_moyce: collapse of a water column on a dry bed, Martin & Moyce (1952)");
  app::Setup setup(0.05715 / 20, {.out = "out/martin_moyce", .end_time = 0.3});
  int n2 = 2;
  double a = 0.05715, tank_length_over_a = 8;
  setup.add_flags(cli);
  cli.add_option("--n2", n2, "column height / width: 1 (square) or 2 (2a high)")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  cli.add_option("--a", a, "column width a [m]")->check(mps::harness::positive("m"))->capture_default_str();
  cli.add_option("--tank-length", tank_length_over_a, "tank inner length / a [-]")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  return mps::harness::main(cli, argc, argv, [&] {
    return setup.with_scheme([&](auto& prm) {
      using Sim = app::SimOf<std::remove_cvref_t<decltype(prm)>>;
      const double height = n2 * a, l0 = prm.spacing, g = prm.gravity.norm();
      const mps::geometry::DamBreak<double> dam{.tank_length = tank_length_over_a * a, .tank_height = 1.5 * height,
                                                .column_length = a, .column_height = height};
      auto particles = app::prepare(prm, dam);  // fills in c0 and the fluid region first
      Sim sim(std::move(particles), prm);
      mps::harness::Run<Sim> run("martin_moyce", sim, setup.o);
      run.probes({"t_s", "front_m", "column_height_m", "T", "Z", "tau", "H"}, [=](const Sim& s) {
        const double t = s.time();
        using S = typename std::remove_cvref_t<decltype(prm)>::S;
        const double front = mps::probes::surge_front(s.particles(), S(l0));
        const double h = mps::probes::water_level(s.particles(), S(0), S(2 * l0), S(l0));
        return std::vector<double>{t, front, h, t * std::sqrt(n2 * g / a), front / a, t * std::sqrt(g / a), h / height};
      }, 0.002);
      run.record(mps::io::JsonObject().set("n2", n2).set("a_m", a).set("column_height_m", height).set(
          "tank_length_m", dam.tank_length));
      return run.execute();
    });
  });
}
