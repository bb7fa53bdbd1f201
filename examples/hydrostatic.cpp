// Still water in a tank: 1 m wide, 0.5 m deep, l0 = 0.01 m by default.
// The bed pressure should settle at rho g H and the water should come to rest.
//
//   hydrostatic --out out/hydrostatic --end-time 2
//
// probes.csv: t_s, p_bed_Pa (mean pressure of the fluid particles in the
// lowest fluid row), mean_speed_m_s (mean speed of all fluid particles).

#include "common/app.hpp"

int main(int argc, char** argv) {
  CLI::App cli("mps hydrostatic: still water in a 1 m wide tank (WC-MPS)");
  app::CommonOptions o{.out = "out/hydrostatic", .dx = 0.01, .end_time = 2.0};
  double width = 1.0, depth = 0.5;
  add_common_flags(cli, o);
  cli.add_option("--width", width, "tank inner width [m]")->check(app::positive("m"))->capture_default_str();
  cli.add_option("--depth", depth, "water depth H [m]")->check(app::positive("m"))->capture_default_str();
  return app::guarded_main(cli, argc, argv, [&] {
    const int threads = app::set_threads(o.threads);
    const mps::geometry::DamBreak<double> tank{
        .tank_length = width, .tank_height = 1.2 * depth, .column_length = width, .column_height = depth};
    auto prepared = app::prepare_case(o, tank);
    const auto out = app::prepare_output(o.out);
    mps::Solver<mps::model<2>> sim(std::move(prepared.particles), prepared.params);
    using Sim = decltype(sim);
    const double l0 = o.dx;
    auto probe = [l0](const Sim& s) {
      const auto& P = s.particles();
      double p_sum = 0, speed = 0;
      std::size_t bed = 0, fluid = 0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != mps::Kind::Fluid) continue;
        const auto c = Eigen::Index(i);
        ++fluid;
        speed += P.u.col(c).norm();
        if (P.x(1, c) < l0) {
          p_sum += P.p[c];
          ++bed;
        }
      }
      return std::vector<double>{s.time(), bed ? p_sum / double(bed) : 0.0, speed / double(fluid)};
    };
    mps::io::JsonObject rec;
    rec.set("width_m", width).set("depth_m", depth).set("rho_g_H_Pa", 1000 * 9.81 * depth);
    return app::run<Sim>("hydrostatic", o, sim, {"t_s", "p_bed_Pa", "mean_speed_m_s"}, probe,
                         o.probe_every > 0 ? o.probe_every : 0.01, rec, threads);
  });
}
