// Whole WC-MPS step (the default model, in double: Step; in float: StepFloat) on a
// 2D dam break (Zhou-like tank: 3.22 m, column 1.2 m x 0.6 m) of about 1e4, 1e5
// and 1e6 particles, at re/l0 = 2.1 and 3.1.
// Each benchmark iteration is one time step, after 20 warm-up steps.
// Counters: particle-steps/s (items/s) and fluid particle-steps/s, seconds per step of every pass,
// neighbour-list entries per particle,
// resident bytes per particle (RSS growth while the solver was built, over N),
// and heap allocations per step inside the time loop (global operator new is
// counted in this binary).
#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>
#include <concepts>
#include <cstdlib>
#include <fstream>
#include <new>
#include <unistd.h>

#include "mps/mps.hpp"

namespace {
std::atomic<long> g_allocations{0};

long rss_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}
}  // namespace

// The replacements pair malloc with free on purpose; GCC cannot see that
// every operator new here is ours.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

template <std::floating_point S>
static void Step(benchmark::State& st) {
  using Model = mps::model<2, S>;
  const double target = double(st.range(0));
  const double ratio = double(st.range(1)) / 10.0;
  const double l0 = 0.6 / std::round(0.6 / std::sqrt(0.72 / target));  // ~target fluid particles
  const mps::geometry::DamBreak<S> dam{.tank_length = S(3.22), .tank_height = S(1.0), .column_length = S(1.2),
                                       .column_height = S(0.6)};
  mps::Parameters<Model> p;
  p.spacing = S(l0);
  p.re_over_l0 = S(ratio);
  const long rss0 = rss_bytes();
  auto particles = dam.prepare(p);
  mps::Solver<Model> sim(std::move(particles), p);
  for (int k = 0; k < 20; ++k) sim.step();
  const long rss1 = rss_bytes();
  const auto n = double(sim.particles().size());
  const auto before = sim.state().pass_seconds;
  const long allocs0 = g_allocations.load();
  for (auto _ : st) sim.step();
  const long allocs = g_allocations.load() - allocs0;
  const auto after = sim.state().pass_seconds;
  const double steps = double(st.iterations());
  st.SetItemsProcessed(std::int64_t(n * steps));
  st.counters["particles"] = n;
  const auto fluid = double(sim.particles().count(mps::Kind::Fluid));
  st.counters["fluid_particles"] = fluid;
  st.counters["fluid_steps/s"] = benchmark::Counter(fluid * steps, benchmark::Counter::kIsRate);
  st.counters["entries/particle"] = double(sim.state().neighbors.list().pairs()) / n;  // list length, skin included
  st.counters["bytes/particle"] = double(rss1 - rss0) / n;
  st.counters["allocs/step"] = double(allocs) / steps;
  st.counters["neighbors_s"] = (after.neighbors - before.neighbors) / steps;
  st.counters["prediction_s"] = (after.prediction - before.prediction) / steps;
  st.counters["pressure_s"] = (after.pressure - before.pressure) / steps;
  st.counters["correction_s"] = (after.correction - before.correction) / steps;
  st.counters["collision_s"] = (after.collision - before.collision) / steps;
  st.counters["checks_s"] = (after.checks - before.checks) / steps;
}

// The sizes and radii of the sweep, for each scalar type.
static void sweep(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{10000, 100000, 1000000}, {21, 31}})
      ->ArgNames({"N", "re_x10"})
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MinTime(2.0);
}
BENCHMARK(Step<double>)->Name("Step")->Apply(sweep);
BENCHMARK(Step<float>)->Name("StepFloat")->Apply(sweep);

BENCHMARK_MAIN();
