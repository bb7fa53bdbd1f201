// Still water in a tank: 1 m wide, 0.5 m deep, l0 = 0.01 m by default.
// The bed pressure should settle at rho g H and the water should come to rest.
//
//   hydrostatic --out out/hydrostatic --end-time 2 [--scheme implicit-mps]
//
// probes.csv: t_s, p_bed_Pa (mean pressure of the fluid particles in the
// lowest fluid row, whose centres are l0/2 above the bed), p_bed_face_Pa (a
// pressure sensor on the bed itself: the fluid pressure interpolated on the
// middle half of the bed, mps::probes::face_pressure, as the wall sensors of
// the dam-break cases), mean_speed_m_s (mean speed of all fluid particles).

#include "common/case.hpp"
#include "mps/probes/pressure_sensor.hpp"

int main(int argc, char** argv) {
  CLI::App cli("mps hydrostatic: still water in a 1 m wide tank");
  app::Setup setup(0.01, {.out = "out/hydrostatic", .end_time = 2.0});
  double width = 1.0, depth = 0.5;
  setup.add_flags(cli);
  cli.add_option("--width", width, "tank inner width [m]")->check(mps::harness::positive("m"))->capture_default_str();
  cli.add_option("--depth", depth, "water depth H [m]")->check(mps::harness::positive("m"))->capture_default_str();
  return mps::harness::main(cli, argc, argv, [&] {
    return setup.with_scheme([&](auto& prm) {
      using Sim = app::SimOf<std::remove_cvref_t<decltype(prm)>>;
      const mps::geometry::DamBreak<double> tank{
          .tank_length = width, .tank_height = 1.2 * depth, .column_length = width, .column_height = depth};
      auto particles = app::prepare(prm, tank);  // fills in c0 and the fluid region first
      Sim sim(std::move(particles), prm);
      mps::harness::Run<Sim> run("hydrostatic", sim, setup.o);
      const double l0 = prm.spacing;
      run.probes({"t_s", "p_bed_Pa", "p_bed_face_Pa", "mean_speed_m_s"}, [l0, width](const Sim& s) {
        const auto& P = s.particles();
        using S = typename Sim::S;
        using V = mps::Vec<2, S>;
        double p_sum = 0, speed = 0;
        std::size_t bed = 0, fluid = 0;
        for (std::size_t i = 0; i < P.size(); ++i) {
          if (P.kind[i] != mps::Kind::Fluid) continue;
          const auto c = Eigen::Index(i);
          ++fluid;
          speed += P.u.col(c).norm();
          if (P.x(1, c) < l0) p_sum += P.p[c], ++bed;
        }
        // The bed's inner face is y = 0. Its middle half keeps the sensor's
        // support clear of the side walls' corners while width / 4 > re
        // (l0 < 0.08 m at the default 1 m width).
        const double face = mps::probes::face_pressure(P, s.state().kernel, V(S(width / 4), S(0)),
                                                       V(S(3 * width / 4), S(0)), S(l0), s.reference().n0, V(S(0), S(1)));
        return std::vector<double>{s.time(), bed ? p_sum / double(bed) : 0.0, face, speed / double(fluid)};
      }, 0.01);
      run.record(mps::io::JsonObject().set("width_m", width).set("depth_m", depth).set(
          "rho_g_H_Pa", prm.eos.density * prm.gravity.norm() * depth));
      return run.execute();
    });
  });
}
