// The library without the harness: a model with one component swapped (the
// Koshizuka & Oka 1996 kernel instead of the cubic one), a dam-break column,
// and the solver's own loop — Solver, every, run_until. Prints the surge front
// of Martin & Moyce's n^2 = 2 column as CSV on stdout.
//
//   plain_api [end_time_s]

#include <cstdio>
#include <cstdlib>

#include "mps/mps.hpp"

struct KoshizukaModel : mps::model<2> {
  using kernel = mps::kernels::Koshizuka<double>;  // one line swaps a component
};

int main(int argc, char** argv) try {
  const double end_time = argc > 1 ? std::atof(argv[1]) : 0.2;  // [s]
  const double a = 0.05715;                                     // column width [m]
  const mps::geometry::DamBreak<double> dam{
      .tank_length = 8 * a, .tank_height = 3 * a, .column_length = a, .column_height = 2 * a};

  mps::Parameters<KoshizukaModel> prm;
  prm.spacing = a / 20;  // [m]
  auto particles = dam.prepare(prm);  // sets c0 = 10 sqrt(2 g h0) (unless set) and the fluid region
  mps::Solver<KoshizukaModel> sim(std::move(particles), prm);
  for (const auto& w : sim.warnings()) std::fprintf(stderr, "%s\n", w.c_str());

  std::printf("t_s,front_m\n");
  sim.every(0.01, [&](const auto& s) {
    std::printf("%.4f,%.6f\n", double(s.time()), mps::probes::surge_front(s.particles(), prm.spacing));
  });
  sim.run_until(end_time);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "error: %s\n", e.what());
  return 2;
}
