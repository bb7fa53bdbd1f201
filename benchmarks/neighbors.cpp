// Neighbour-search microbenchmark: jittered lattice (jitter +-0.1 l0 per axis,
// fixed seed), N x re/l0 x D, timing separately
//   Build          first build of a new cell list (allocations included),
//   Rebuild        rebuild after a small move (every point moved by <= 0.01 l0),
//   Traverse       visit all pairs of the list, summing distances,
//   SortedRebuild / SortedTraverse   the same after sorting the points by cell,
//   Subdivisions   SortedRebuild with cells of edge re / m (third argument m;
//                  the others use the cell list's default for D).
// Counters: particles/s (items), pairs/s, and `pairs`, the number of unordered
// pairs closer than re (each pair once), to compare with other codes on the
// same point set.
#include <benchmark/benchmark.h>

#include <cmath>
#include <algorithm>
#include <random>
#include <vector>

#include "mps/neighbors/cell_list.hpp"

namespace {

template <int D>
mps::VecField<D> lattice(std::size_t n, double l0) {
  const auto side = static_cast<std::size_t>(std::llround(std::ceil(std::pow(double(n), 1.0 / D) - 1e-9)));
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> jitter(-0.1 * l0, 0.1 * l0);
  mps::VecField<D> x(D, Eigen::Index(n));
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    for (int d = 0; d < D; ++d) {
      x(d, Eigen::Index(i)) = (double(rest % side) + 0.5) * l0 + jitter(rng);
      rest /= side;
    }
  }
  return x;
}

template <int D>
struct Setup {
  mps::VecField<D> x;
  mps::Vec<D> lo, hi;
  double re;
  Setup(std::size_t n, double ratio) : x(lattice<D>(n, 1.0)), re(ratio) {
    lo = x.rowwise().minCoeff().array() - 1.0;
    hi = x.rowwise().maxCoeff().array() + 1.0;
  }
};

// Reorders the points by cell (as the solver does periodically) and rebuilds.
template <int D>
void sort_by_cell(mps::VecField<D>& x, mps::neighbors::CellList<D>& cells) {
  mps::VecField<D> y(D, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) y.col(i) = x.col(cells.cell_order()[std::size_t(i)]);
  x.swap(y);
  cells.build(x);
}

// A point set with its cell list and neighbour list built (optionally after
// sorting the points by cell): the starting state of Rebuild and Traverse.
template <int D>
struct Listed : Setup<D> {
  mps::neighbors::CellList<D> cells;
  mps::neighbors::NeighborList nl;
  Listed(const benchmark::State& st, bool sorted, int subdivisions = 1)
      : Setup<D>(std::size_t(st.range(0)), double(st.range(1)) / 10.0),
        cells(this->lo, this->hi, this->re, subdivisions) {
    cells.build(this->x);
    if (sorted) sort_by_cell(this->x, cells);
    cells.neighbor_list(this->x, this->re, nl);
  }
};

void counters(benchmark::State& st, std::size_t n, std::size_t ordered_pairs) {
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
  st.counters["pairs"] = double(ordered_pairs / 2);
  st.counters["pairs/s"] = benchmark::Counter(double(ordered_pairs / 2) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["nbr/particle"] = double(ordered_pairs) / double(n);
}

template <int D>
void Build(benchmark::State& st) {
  Setup<D> s(std::size_t(st.range(0)), double(st.range(1)) / 10.0);
  mps::neighbors::NeighborList nl;
  for (auto _ : st) {
    mps::neighbors::CellList<D> cells(s.lo, s.hi, s.re);
    cells.build(s.x);
    cells.neighbor_list(s.x, s.re, nl);
    benchmark::DoNotOptimize(nl.index.data());
  }
  counters(st, std::size_t(s.x.cols()), nl.pairs());
}

template <int D, bool Sorted, bool ByArgument = false>
void Rebuild(benchmark::State& st) {
  Listed<D> s = ByArgument ? Listed<D>(st, Sorted, int(st.range(2))) : Listed<D>(st, Sorted);
  auto& cells = s.cells;
  auto& nl = s.nl;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> move(-0.01, 0.01);
  mps::VecField<D> moved = s.x;
  for (Eigen::Index i = 0; i < moved.cols(); ++i)
    for (int d = 0; d < D; ++d) moved(d, i) += move(rng);
  bool flip = false;
  for (auto _ : st) {
    const auto& x = flip ? s.x : moved;
    cells.build(x);
    cells.neighbor_list(x, s.re, nl);
    benchmark::DoNotOptimize(nl.index.data());
    flip = !flip;
  }
  counters(st, std::size_t(s.x.cols()), nl.pairs());
}

template <int D, bool Sorted>
void Traverse(benchmark::State& st) {
  Listed<D> s(st, Sorted);
  auto& nl = s.nl;
  const auto n = std::ptrdiff_t(s.x.cols());
  for (auto _ : st) {
    double sum = 0;
#pragma omp parallel for reduction(+ : sum) schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const mps::Vec<D> xi = s.x.col(i);
      for (const auto j : nl[std::size_t(i)]) sum += (s.x.col(j) - xi).norm();
    }
    benchmark::DoNotOptimize(sum);
  }
  counters(st, std::size_t(n), nl.pairs());
}

void sweep(benchmark::internal::Benchmark* b) {
  for (long n : {10000L, 100000L, 1000000L})
    for (long r10 : {21L, 31L, 40L}) b->Args({n, r10});
  b->ArgNames({"N", "re_x10"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

void by_subdivision(benchmark::internal::Benchmark* b) {
  for (long n : {100000L, 1000000L})
    for (long r10 : {21L, 31L})
      for (long m : {1L, 2L, 3L}) b->Args({n, r10, m});
  b->ArgNames({"N", "re_x10", "m"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

// Memory bandwidth of this machine (one thread): copy of a 256 MiB array, to
// set the rebuild times against the floor (bytes moved / bandwidth).
void CopyBandwidth(benchmark::State& st) {
  std::vector<double> a(std::size_t(32) << 20, 1.0), b(a.size());
  for (auto _ : st) {
    std::copy(a.begin(), a.end(), b.begin());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  st.SetBytesProcessed(std::int64_t(st.iterations()) * std::int64_t(2 * a.size() * sizeof(double)));
}
BENCHMARK(CopyBandwidth)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK(Build<2>)->Apply(sweep);
BENCHMARK(Build<3>)->Apply(sweep);
BENCHMARK(Rebuild<2, false>)->Name("Rebuild<2>")->Apply(sweep);
BENCHMARK(Rebuild<3, false>)->Name("Rebuild<3>")->Apply(sweep);
BENCHMARK(Traverse<2, false>)->Name("Traverse<2>")->Apply(sweep);
BENCHMARK(Traverse<3, false>)->Name("Traverse<3>")->Apply(sweep);
BENCHMARK(Rebuild<2, true>)->Name("SortedRebuild<2>")->Apply(sweep);
BENCHMARK(Rebuild<3, true>)->Name("SortedRebuild<3>")->Apply(sweep);
BENCHMARK(Rebuild<2, true, true>)->Name("Subdivisions<2>")->Apply(by_subdivision);
BENCHMARK(Rebuild<3, true, true>)->Name("Subdivisions<3>")->Apply(by_subdivision);
BENCHMARK(Traverse<2, true>)->Name("SortedTraverse<2>")->Apply(sweep);
BENCHMARK(Traverse<3, true>)->Name("SortedTraverse<3>")->Apply(sweep);

BENCHMARK_MAIN();
