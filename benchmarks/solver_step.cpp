// Whole WC-MPS step (the default model, in double: Step; in float: StepFloat)
// on a 2D dam break (Zhou-like tank: 3.22 m, column 1.2 m x 0.6 m) of about
// 1e4, 1e5 and 1e6 particles, at re/l0 = 2.1 and 3.1; StepDelta: the same
// with the diffusive WC-MPS (its defaults), at re/l0 = 3.1; Step3D: a 3D dam break (the
// SPHERIC Test 2 tank, column 1.2 m x 1 m x 0.55 m) of about 1e5 and 1e6 particles;
// StepDelta3D: the same with the diffusive WC-MPS at re/l0 = 3.1;
// StepDeltaTangential: StepDelta at 1e5 with the shift tangential near the
// free surface (integrators::FractionalStep::parameters::shifting_tangential).
// Each benchmark iteration is one time step, after 20 warm-up steps.
// Counters: particle-steps/s (items/s) and fluid particle-steps/s, seconds per step of every pass,
// neighbour-list entries per particle, nanoseconds per list entry of each pass and
// the list's size in bytes (what each pass streams besides the particle fields),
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
#include <malloc.h>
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

// Runs the step loop of a built solver and reports the counters; rss0 is the
// resident size before the particles were made.
template <class Sim>
static void measure(benchmark::State& st, Sim& sim, long rss0) {
  for (int k = 0; k < 20; ++k) sim.step();
  // bytes/particle: what the solver holds, the blocks freed before (the
  // geometry's growth, the first list build) that the allocator kept
  // returned to the system first; raw_bytes/particle: without that.
  const long raw1 = rss_bytes();
  malloc_trim(0);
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
  st.counters["raw_bytes/particle"] = double(raw1 - rss0) / n;
  st.counters["allocs/step"] = double(allocs) / steps;
  st.counters["neighbors_s"] = (after.neighbors - before.neighbors) / steps;
  st.counters["prediction_s"] = (after.prediction - before.prediction) / steps;
  st.counters["pressure_s"] = (after.pressure - before.pressure) / steps;
  st.counters["correction_s"] = (after.correction - before.correction) / steps;
  st.counters["collision_s"] = (after.collision - before.collision) / steps;
  st.counters["checks_s"] = (after.checks - before.checks) / steps;
  // The profile of a pass: time per list entry it walks (every entry, skin
  // included, is visited once per pass), and the bytes of the list itself
  // (index + offset), which each pass streams once.
  const double entries = double(sim.state().neighbors.list().pairs());
  st.counters["ns/entry_prediction"] = 1e9 * (after.prediction - before.prediction) / steps / entries;
  st.counters["ns/entry_pressure"] = 1e9 * (after.pressure - before.pressure) / steps / entries;
  st.counters["ns/entry_correction"] = 1e9 * (after.correction - before.correction) / steps / entries;
  st.counters["list_bytes"] = entries * sizeof(mps::Index) + (n + 1) * sizeof(mps::Index);
}

template <class Model, bool Tangential = false>
static void Step(benchmark::State& st) {
  using S = typename Model::scalar;
  const double target = double(st.range(0));
  const double ratio = double(st.range(1)) / 10.0;
  const double l0 = 0.6 / std::round(0.6 / std::sqrt(0.72 / target));  // ~target fluid particles
  const mps::geometry::DamBreak<S> dam{.tank_length = S(3.22), .tank_height = S(1.0), .column_length = S(1.2),
                                       .column_height = S(0.6)};
  mps::Parameters<Model> p;
  p.spacing = S(l0);
  p.re_over_l0 = S(ratio);
  if constexpr (Tangential) p.integrator.shifting_tangential = true;
  const long rss0 = rss_bytes();
  auto particles = dam.prepare(p);
  mps::Solver<Model> sim(std::move(particles), p);
  measure(st, sim, rss0);
}

// The same in 3D: the SPHERIC Test 2 tank without the box (3.22 m x 1 m x
// 1 m walls, column 1.2 m x 1 m x 0.55 m), at the spacing that gives about N
// particles in all (the tank's solid layers included).
template <class Model>
static void Step3D(benchmark::State& st) {
  using Tank = mps::geometry::BoxTank<double>;
  const double target = double(st.range(0));
  const double ratio = double(st.range(1)) / 10.0;
  Tank tank{.tank_length = 3.22, .tank_width = 1.0, .tank_height = 1.0};
  tank.water = {{mps::Vec<3>(0, 0, 0), mps::Vec<3>(1.2, 1.0, 0.55)}};
  mps::Parameters<Model> p;
  p.re_over_l0 = ratio;
  double lo = 0.002, hi = 0.2;  // bisection on the estimated count
  for (int k = 0; k < 60; ++k) {
    const double mid = std::sqrt(lo * hi);
    p.spacing = mid;
    (tank.estimated_particles(mid, Tank::layers_for(p)) > target ? lo : hi) = mid;
  }
  p.spacing = 0.0005 * std::round(hi / 0.0005);
  const long rss0 = rss_bytes();
  auto particles = tank.prepare(p);
  mps::Solver<Model> sim(std::move(particles), p);
  measure(st, sim, rss0);
}

// The sizes and radii of the sweep, for each scalar type.
static void sweep(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{10000, 100000, 1000000}, {21, 31}})
      ->ArgNames({"N", "re_x10"})
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MinTime(2.0);
}
BENCHMARK(Step<mps::model<2>>)->Name("Step")->Apply(sweep);
BENCHMARK(Step<mps::model<2, float>>)->Name("StepFloat")->Apply(sweep);
// The diffusive WC-MPS (mps::delta_wc_mps_model<2>) at its default radius.
BENCHMARK(Step<mps::delta_wc_mps_model<2>>)
    ->Name("StepDelta")
    ->ArgsProduct({{10000, 100000, 1000000}, {31}})
    ->ArgNames({"N", "re_x10"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(Step<mps::delta_wc_mps_model<2>, true>)
    ->Name("StepDeltaTangential")
    ->ArgsProduct({{100000}, {31}})
    ->ArgNames({"N", "re_x10"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(Step3D<mps::model<3>>)
    ->Name("Step3D")
    ->ArgsProduct({{100000, 1000000}, {21, 31}})
    ->ArgNames({"N", "re_x10"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
// In 3D most of the tank's solid particles are dry (the diffusive scheme's
// wall pressure walks only the lists of those with fluid in range).
BENCHMARK(Step3D<mps::delta_wc_mps_model<3>>)
    ->Name("StepDelta3D")
    ->ArgsProduct({{100000, 1000000}, {31}})
    ->ArgNames({"N", "re_x10"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK_MAIN();
