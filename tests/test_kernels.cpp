// Kernel contract and reference quantities n0, lambda (Koshizuka & Oka 1996; Jafari
// Nodoushan et al. 2015, eq. 3, 4, 10, 11).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "mps/kernels/cubic.hpp"
#include "mps/kernels/koshizuka.hpp"
#include "mps/kernels/reference.hpp"

using mps::kernels::Cubic;
using mps::kernels::Koshizuka;

namespace {

// The kernel formulas written out again, independently of the headers, so the
// lattice sums below are computed by hand rather than by the code under test.
double formula(const Cubic<double>&, double r, double re) { return r < re ? std::pow(1.0 - r / re, 3) : 0.0; }
double formula(const Koshizuka<double>&, double r, double re) { return r < re ? re / r - 1.0 : 0.0; }

// Lattice shells: squared distance (in units of l0^2) and how many lattice
// points lie on it, counted by hand (r2(k) for the square lattice Z^2 and
// r3(k) for the cubic lattice Z^3), for all shells with |k| < 4.
const std::vector<std::pair<int, int>> shells_2d = {{1, 4}, {2, 4}, {4, 4}, {5, 8}, {8, 4}, {9, 4}, {10, 8}, {13, 8}};
const std::vector<std::pair<int, int>> shells_3d = {{1, 6},   {2, 12},  {3, 8},   {4, 6},   {5, 24},
                                                    {6, 24},  {8, 12},  {9, 30},  {10, 24}, {11, 24},
                                                    {12, 8},  {13, 24}, {14, 48}};

template <class K>
std::pair<double, double> by_hand(const K& k, const std::vector<std::pair<int, int>>& shells, double ratio) {
  double sw = 0, swr2 = 0;
  for (auto [k2, count] : shells) {
    const double r = std::sqrt(double(k2));
    const double w = formula(k, r, ratio);
    sw += count * w;
    swr2 += count * w * k2;
  }
  return {sw, swr2 / sw};
}

}  // namespace

TEMPLATE_TEST_CASE("kernel contract: zero at re, non-negative, non-increasing", "[kernels]", Cubic<double>,
                   Koshizuka<double>) {
  static_assert(mps::kernels::Kernel<TestType>);
  for (double re : {0.021, 0.031, 1.0, 4.0}) {
    const TestType w(re);
    CHECK(w.radius() == re);
    CHECK(w(re) == 0.0);
    CHECK(w(1.5 * re) == 0.0);
    double prev = w(1e-6 * re);
    for (int k = 1; k <= 1000; ++k) {
      const double r = re * k / 1000.0;
      const double v = w(r);
      CHECK(v >= 0.0);
      CHECK(v <= prev);
      prev = v;
    }
  }
  CHECK_THROWS_AS(TestType(0.0), mps::InvalidArgument);
  CHECK_THROWS_AS(TestType(-1.0), mps::InvalidArgument);
}

TEMPLATE_TEST_CASE("lattice n0 and lambda match hand-computed shell sums", "[kernels]", Cubic<double>,
                   Koshizuka<double>) {
  const double l0 = 0.01;
  for (double ratio : {2.1, 4.0}) {
    const TestType w(ratio * l0);
    INFO("re/l0 = " << ratio);
    {
      const auto ref = mps::kernels::lattice_reference<2>(w, l0);
      const auto [n0, lam] = by_hand(w, shells_2d, ratio);
      CHECK(ref.n0 == Approx(n0).epsilon(1e-12));
      CHECK(ref.lambda == Approx(lam * l0 * l0).epsilon(1e-12));
    }
    {
      const auto ref = mps::kernels::lattice_reference<3>(w, l0);
      const auto [n0, lam] = by_hand(w, shells_3d, ratio);
      CHECK(ref.n0 == Approx(n0).epsilon(1e-12));
      CHECK(ref.lambda == Approx(lam * l0 * l0).epsilon(1e-12));
    }
  }
}

TEST_CASE("cubic lattice n0 at re = 2.1 l0, written out", "[kernels]") {
  // 2D: 4 neighbours at l0, 4 at sqrt(2) l0, 4 at 2 l0.
  const double expected = 4 * std::pow(1 - 1 / 2.1, 3) + 4 * std::pow(1 - std::sqrt(2.0) / 2.1, 3) +
                          4 * std::pow(1 - 2 / 2.1, 3);
  CHECK(mps::kernels::lattice_reference<2>(Cubic<double>(2.1), 1.0).n0 == Approx(expected).epsilon(1e-14));
}

TEMPLATE_TEST_CASE("integral n0 and lambda match the closed forms", "[kernels]", Cubic<double>, Koshizuka<double>) {
  // Closed forms of (1/l0^D) int W dv and int W r^2 dv / int W dv:
  //  cubic:     2D  pi re^2/10, re^2/7      3D  pi re^3/15, 3 re^2/14
  //  Koshizuka: 2D  pi re^2,    re^2/6      3D  2 pi re^3/3, 3 re^2/10
  const bool cubic = std::is_same_v<TestType, Cubic<double>>;
  const double pi = std::numbers::pi;
  const double l0 = 0.01;
  for (double ratio : {2.1, 3.1, 4.0}) {
    const double re = ratio * l0;
    const TestType w(re);
    const auto r2 = mps::kernels::integral_reference<2>(w, l0);
    const auto r3 = mps::kernels::integral_reference<3>(w, l0);
    CHECK(r2.n0 == Approx(cubic ? pi * ratio * ratio / 10 : pi * ratio * ratio).epsilon(1e-12));
    CHECK(r2.lambda == Approx(cubic ? re * re / 7 : re * re / 6).epsilon(1e-12));
    CHECK(r3.n0 == Approx(cubic ? pi * std::pow(ratio, 3) / 15 : 2 * pi * std::pow(ratio, 3) / 3).epsilon(1e-12));
    CHECK(r3.lambda == Approx(cubic ? 3 * re * re / 14 : 3 * re * re / 10).epsilon(1e-12));
  }
}

TEST_CASE("the checkerboard carries the lattice's largest MPS Laplacian eigenvalue (cubic kernel)", "[kernels]") {
  // mu(k) = sum_j w_j (1 - cos k.r_j) over the lattice neighbours, by brute
  // force on a grid of wavenumbers k in [0, pi/l0]^D (both ends included):
  // the checkerboard's 2 W_odd is mu(pi, ..., pi) and, to 0.1 %, the largest.
  for (const double ratio : {2.1, 2.5, 3.1, 4.0}) {
    const Cubic<double> w(ratio);
    for (const int dim : {2, 3}) {
      const double w_odd = dim == 2 ? mps::kernels::lattice_checkerboard_weight<2>(w, 1.0)
                                    : mps::kernels::lattice_checkerboard_weight<3>(w, 1.0);
      std::vector<std::pair<std::vector<double>, double>> points;  // (lattice offset r_j / l0, w_j)
      const int m = int(std::ceil(ratio));
      for (int a = -m; a <= m; ++a)
        for (int b = -m; b <= m; ++b)
          for (int c = (dim == 3 ? -m : 0); c <= (dim == 3 ? m : 0); ++c) {
            const double r = std::sqrt(double(a * a + b * b + c * c));
            if (r > 0 && r < ratio) points.push_back({{double(a), double(b), double(c)}, formula(w, r, ratio)});
          }
      const int steps = dim == 2 ? 60 : 18;
      double largest = 0, at_pi = 0;
      for (int i = 0; i <= steps; ++i)
        for (int j = 0; j <= steps; ++j)
          for (int l = 0; l <= (dim == 3 ? steps : 0); ++l) {
            const double k[3] = {std::numbers::pi * i / steps, std::numbers::pi * j / steps,
                                 std::numbers::pi * l / steps};
            double mu = 0;
            for (const auto& [x, wj] : points) mu += wj * (1 - std::cos(k[0] * x[0] + k[1] * x[1] + k[2] * x[2]));
            largest = std::max(largest, mu);
            if (i == steps && j == steps && (dim == 2 || l == steps)) at_pi = mu;
          }
      INFO("re = " << ratio << " l0, " << dim << "D: 2 W_odd = " << 2 * w_odd << ", largest mu = " << largest);
      CHECK(at_pi == Approx(2 * w_odd).epsilon(1e-12));
      CHECK(largest <= 2 * w_odd * (1 + 1e-3));
    }
  }
}
