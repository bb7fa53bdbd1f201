// Cell-list neighbour search against the brute-force oracle: same pair set.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "mps/neighbors/brute_force.hpp"
#include "mps/neighbors/cell_list.hpp"
#include "mps/neighbors/verlet.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using mps::neighbors::NeighborList;

namespace {

template <int D>
mps::VecField<D> random_points(std::size_t n, double extent, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, extent);
  mps::VecField<D> x(D, static_cast<Eigen::Index>(n));
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    for (int d = 0; d < D; ++d) x(d, i) = u(rng);
  return x;
}

// Regular lattice of spacing l0 with a uniform jitter of +-jitter*l0 per axis.
template <int D>
mps::VecField<D> jittered_lattice(std::size_t n, double l0, double jitter, unsigned seed) {
  const auto side = static_cast<std::size_t>(std::ceil(std::pow(double(n), 1.0 / D)));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * l0, jitter * l0);
  mps::VecField<D> x(D, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    for (int d = 0; d < D; ++d) {
      x(d, static_cast<Eigen::Index>(i)) = (double(rest % side) + 0.5) * l0 + u(rng);
      rest /= side;
    }
  }
  return x;
}

std::vector<std::vector<mps::Index>> as_sets(const NeighborList& nl) {
  std::vector<std::vector<mps::Index>> s(nl.size());
  for (std::size_t i = 0; i < nl.size(); ++i) {
    s[i].assign(nl[i].begin(), nl[i].end());
    std::sort(s[i].begin(), s[i].end());
  }
  return s;
}

// Keeps the oracle's neighbours closer than r (exact subset of a larger-radius
// brute-force list, so one O(N^2) pass serves several radii).
template <int D>
std::vector<std::vector<mps::Index>> restrict_to(const std::vector<std::vector<mps::Index>>& big,
                                                 const mps::VecField<D>& x, double r) {
  std::vector<std::vector<mps::Index>> out(big.size());
  for (std::size_t i = 0; i < big.size(); ++i)
    for (auto j : big[i])
      if ((x.col(j) - x.col(static_cast<Eigen::Index>(i))).squaredNorm() < r * r) out[i].push_back(j);
  return out;
}

// The cell list at every subdivision (cells of edge search / m), searched at
// its search size and with cells a quarter larger than the radius (the rows
// are cut by the radius, not the cell size): the same pairs as `expected`.
// Sets of more than 10^4 points: m = 1 and 2 at the search size only.
template <int D>
std::size_t check_cell_list(const mps::VecField<D>& x, const mps::Vec<D>& lo, const mps::Vec<D>& hi, double radius,
                            const std::vector<std::vector<mps::Index>>& expected) {
  std::size_t pairs = 0;
  const bool large = x.cols() > 10000;
  for (int m = 1; m <= (large ? 2 : 4); ++m)
    for (double search : {radius, 1.25 * radius}) {
      if (large && search != radius) continue;
      INFO("subdivisions " << m << ", search size / radius " << search / radius);
      mps::neighbors::CellList<D> cells(lo, hi, search, m);
      cells.build(x);
      NeighborList nl;
      cells.neighbor_list(x, radius, nl);
      REQUIRE(nl.size() == static_cast<std::size_t>(x.cols()));
      const auto got = as_sets(nl);
      std::size_t mismatches = 0;
      for (std::size_t i = 0; i < got.size(); ++i) mismatches += (got[i] != expected[i]);
      CHECK(mismatches == 0);
      pairs = nl.pairs();
    }
  return pairs;
}

template <int D>
void compare_on(const mps::VecField<D>& x, double l0, const char* what) {
  // Box: the points' bounding box, widened by a ragged, non-cell-multiple margin.
  const mps::Vec<D> lo = x.rowwise().minCoeff().array() - 0.37 * l0;
  const mps::Vec<D> hi = x.rowwise().maxCoeff().array() + 0.61 * l0;
  NeighborList oracle;
  mps::neighbors::brute_force<D>(x, 4.0 * l0, oracle);
  const auto big = as_sets(oracle);
  for (double ratio : {2.1, 3.1, 4.0}) {
    INFO(what << ", D = " << D << ", N = " << x.cols() << ", re/l0 = " << ratio);
    const auto expected = restrict_to<D>(big, x, ratio * l0);
    std::size_t total = 0;
    for (const auto& e : expected) total += e.size();
    CHECK(check_cell_list<D>(x, lo, hi, ratio * l0, expected) == total);
    CHECK(total > 0);
  }
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("cell list equals brute force on random and jittered sets", "[neighbors][heavy]", ((int D), D), 2,
                       3) {
  const double l0 = 0.01;
  for (std::size_t n : {std::size_t{1000}, std::size_t{100000}}) {
    const double extent = l0 * std::pow(double(n), 1.0 / D);
    compare_on<D>(random_points<D>(n, extent, 42 + D), l0, "random");
    compare_on<D>(jittered_lattice<D>(n, l0, 0.1, 7 + D), l0, "jittered lattice");
  }
}

TEMPLATE_TEST_CASE_SIG("cell list edge cases: faces, empty cells, one cell", "[neighbors]", ((int D), D), 2, 3) {
  SECTION("points exactly on cell faces and pairs exactly at the radius") {
    // Spacing 0.5 with cell edge 1: every other lattice plane is a cell face,
    // and pairs at distance exactly 1 = radius must be excluded (r < re).
    const auto x = jittered_lattice<D>(D == 2 ? 400 : 512, 0.5, 0.0, 1);
    mps::Vec<D> lo = mps::Vec<D>::Constant(0.25), hi = x.rowwise().maxCoeff();
    NeighborList oracle;
    mps::neighbors::brute_force<D>(x, 1.0, oracle);
    check_cell_list<D>(x, lo, hi, 1.0, as_sets(oracle));
  }
  SECTION("clustered points leave most cells empty") {
    auto x = random_points<D>(600, 0.05, 3);
    x.rightCols(300).array() += 0.9;  // second cluster far away
    const mps::Vec<D> lo = mps::Vec<D>::Zero(), hi = mps::Vec<D>::Constant(1.0);
    NeighborList oracle;
    mps::neighbors::brute_force<D>(x, 0.02, oracle);
    mps::neighbors::CellList<D> probe(lo, hi, 0.02, 1), halves(lo, hi, 0.02, 2);
    CHECK(probe.cell_count() == static_cast<std::size_t>(std::pow(50, D)));
    CHECK(halves.cell_count() == static_cast<std::size_t>(std::pow(100, D)));
    CHECK(halves.cell_size() == Approx(0.01));
    check_cell_list<D>(x, lo, hi, 0.02, as_sets(oracle));
  }
  SECTION("a box smaller than one cell") {
    const auto x = random_points<D>(200, 0.1, 5);
    const mps::Vec<D> lo = mps::Vec<D>::Zero(), hi = mps::Vec<D>::Constant(0.1);
    mps::neighbors::CellList<D> one(lo, hi, 0.5, 1);
    CHECK(one.cell_count() == 1);
    NeighborList oracle;
    mps::neighbors::brute_force<D>(x, 0.5, oracle);
    check_cell_list<D>(x, lo, hi, 0.5, as_sets(oracle));
  }
  SECTION("coincident points are each other's neighbours, never their own") {
    // 100 points on one spot (more than one chunk of candidates, and every
    // distance among them 0), 100 around it; the list skips a particle by
    // its place, not by its distance.
    auto x = random_points<D>(200, 0.1, 11);
    for (Eigen::Index i = 0; i < 200; i += 2) x.col(i) = mps::Vec<D>::Constant(0.05);
    const mps::Vec<D> lo = mps::Vec<D>::Zero(), hi = mps::Vec<D>::Constant(0.1);
    NeighborList oracle;
    mps::neighbors::brute_force<D>(x, 0.03, oracle);
    CHECK(oracle[0].size() >= 99);
    check_cell_list<D>(x, lo, hi, 0.03, as_sets(oracle));
  }
  SECTION("a point outside the box is an error that names it") {
    auto x = random_points<D>(50, 1.0, 9);
    x(0, 17) = 1.5;
    mps::neighbors::CellList<D> cells(mps::Vec<D>::Zero(), mps::Vec<D>::Constant(1.0), 0.1);
    CHECK_THROWS_WITH(cells.build(x), Catch::Contains("point 17") && Catch::Contains("outside"));
    x(0, 17) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(cells.build(x), mps::InvalidArgument);
  }
  SECTION("subdivisions outside [1, 4] are refused") {
    CHECK_THROWS_WITH((mps::neighbors::CellList<D>(mps::Vec<D>::Zero(), mps::Vec<D>::Constant(1.0), 0.1, 0)),
                      Catch::Contains("subdivisions must be in [1, 4]"));
    CHECK_THROWS_AS((mps::neighbors::CellList<D>(mps::Vec<D>::Zero(), mps::Vec<D>::Constant(1.0), 0.1, 5)),
                    mps::InvalidArgument);
  }
  SECTION("a radius beyond the search size is refused") {
    const auto x = random_points<D>(50, 1.0, 9);
    mps::neighbors::CellList<D> cells(mps::Vec<D>::Zero(), mps::Vec<D>::Constant(1.0), 0.1);
    cells.build(x);
    NeighborList nl;
    CHECK_THROWS_AS(cells.neighbor_list(x, 0.2, nl), mps::InvalidArgument);
  }
}

TEMPLATE_TEST_CASE_SIG("every write of any list gets a version no list has had", "[neighbors]", ((int D), D), 2, 3) {
  // What is derived from a list is kept with its version (the boundary's
  // settled particles): two lists, each written as often, must not share one.
  const auto x = random_points<D>(200, 1.0, 5);
  mps::neighbors::CellList<D> cells(mps::Vec<D>::Zero(), mps::Vec<D>::Constant(1.0), 0.1);
  cells.build(x);
  NeighborList a, b;
  CHECK(a.version == 0);
  std::vector<std::uint64_t> seen;
  for (int k = 0; k < 3; ++k) {
    cells.neighbor_list(x, 0.1, a);
    seen.push_back(a.version);
    mps::neighbors::brute_force<D>(x, 0.1, b);
    seen.push_back(b.version);
  }
  for (std::size_t k = 1; k < seen.size(); ++k) CHECK(seen[k] > seen[k - 1]);
  CHECK(seen.front() > 0);
}

TEMPLATE_TEST_CASE_SIG("the Verlet list holds every pair within re + skin, those within re first", "[neighbors]",
                       ((int D), D), 2, 3) {
  const double l0 = 0.01;
  const auto x = jittered_lattice<D>(D == 2 ? 2500 : 8000, l0, 0.2, 11 + D);
  const mps::Vec<D> lo = x.rowwise().minCoeff().array() - l0, hi = x.rowwise().maxCoeff().array() + l0;
  NeighborList big;
  mps::neighbors::brute_force<D>(x, 3.6 * l0, big);
  // re + skin = 2.5 l0: one cell per radius; 3.5 l0: two (half-cells).
  using Verlet = mps::neighbors::VerletCellList<D, double>;
  for (const auto& [re, cells] : {std::pair{2.1, 1}, std::pair{3.1, 2}}) {
    INFO("re / l0 = " << re);
    typename Verlet::parameters prm;
    prm.reorder_every = 0;
    Verlet v(prm, lo, hi, re * l0, l0);
    CHECK(v.search().subdivisions() == cells);
    auto y = x;
    v.rebuild(y, [](const std::vector<mps::Index>&) {});
    CHECK(as_sets(v.list()) == restrict_to<D>(as_sets(big), x, v.radius()));
    std::size_t misplaced = 0;
    for (std::size_t i = 0; i < v.list().size(); ++i) {
      bool skin = false;
      for (const auto j : v.list()[i]) {
        const bool inside = (x.col(j) - x.col(Eigen::Index(i))).norm() < re * l0;
        misplaced += inside && skin;
        skin = skin || !inside;
      }
    }
    CHECK(misplaced == 0);
  }
}

#ifdef _OPENMP
TEMPLATE_TEST_CASE_SIG("one list reused: the same list on 1, 2, 3 and 5 threads as the counts rise (a little or much) and fall",
                       "[neighbors]", ((int D), D), 2, 3) {
  // Each thread writes into a part of the reused list sized from the last
  // list's counts; when the counts rise by more than the margin (the points
  // squeezed together) a part spills into a buffer and the parts are merged;
  // when they rise by less, step by step, past the storage's room, the
  // storage is allocated anew. Every path must give the list a fresh
  // single-threaded search gives, entry for entry, and that list must equal
  // the brute force.
  const double l0 = 0.01, radius = 3.1 * l0;
  const auto loose = jittered_lattice<D>(D == 2 ? 10000 : 15625, l0, 0.2, 5 + D);
  const mps::Vec<D> lo = loose.rowwise().minCoeff().array() - l0, hi = loose.rowwise().maxCoeff().array() + l0;
  // Squeezed by 0.985, 0.97, 0.955: 4-5 % (2D), 5-6 % (3D) more neighbours
  // each (less than the margin); by 0.75: 1.8x (2D), 2.4x (3D) the neighbours.
  const std::vector<double> scales{1, 0.985, 0.97, 0.955, 0.75};
  std::vector<mps::VecField<D>> sets;
  std::vector<NeighborList> oracles(scales.size());
  for (std::size_t k = 0; k < scales.size(); ++k) {
    sets.push_back(scales[k] * loose);
    mps::neighbors::brute_force<D>(sets[k], radius, oracles[k]);
  }
  const int threads = omp_get_max_threads();
  for (int nt : {1, 2, 3, 5}) {
    INFO(nt << " threads");
    mps::neighbors::CellList<D> cells(lo, hi, radius);
    NeighborList reused;
    int step = 0;
    std::size_t last = 0;
    for (std::size_t k : {0, 1, 2, 3, 4, 4, 0, 4}) {
      INFO("list " << step++ << ": points squeezed by " << scales[k]);
      cells.build(sets[k]);
      omp_set_num_threads(nt);
      cells.neighbor_list(sets[k], radius, reused);
      // Storage that grows gets a little room (1/16 and a few thousand
      // entries a part), not the doubling of std::vector (up to 2x the
      // entries here); one thread grows its first list by std::vector's
      // own means.
      if (nt > 1 && reused.pairs() >= last) CHECK(reused.index.capacity() < reused.pairs() * 3 / 2);
      last = reused.pairs();
      omp_set_num_threads(1);
      NeighborList fresh;
      cells.neighbor_list(sets[k], radius, fresh);
      omp_set_num_threads(threads);
      CHECK(reused.offset == fresh.offset);
      CHECK(reused.index == fresh.index);
      if (nt == 1) CHECK(as_sets(fresh) == as_sets(oracles[k]));
    }
  }
}
#endif
