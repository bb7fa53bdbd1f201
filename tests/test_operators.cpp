// MPS operators (the code the solver runs) on a regular lattice patch, evaluated at particles whose
// kernel support lies entirely inside the patch. With the lattice n0 and
// lambda, the operators are exact for these fields (Koshizuka & Oka 1996):
//  - gradient of a linear field: sum_j (a.r_ij) r_ij W/r^2 = (n0/D) a, because
//    the lattice second-moment tensor sum r r^T W/r^2 is isotropic (n0/D) I;
//  - divergence of u = A x: trace(A) for the same reason;
//  - Laplacian of |x|^2: sum_j (2 x_i.r_ij + r^2) W = lambda n0 (odd terms cancel),
//    so 2D/(lambda n0) * lambda n0 = 2D.
// The only error left is floating-point round-off in sums of ~10-250 terms of
// size |grad|*l0; a relative tolerance of 1e-11 leaves room for that and for
// the patch offset from the origin, and fails for any real discretisation error
// (the jittered check below shows the size of a genuine O(jitter) error).
#include <catch2/catch.hpp>

#include <random>

#include "mps/kernels/cubic.hpp"
#include "mps/kernels/koshizuka.hpp"
#include "mps/kernels/reference.hpp"
#include "mps/neighbors/cell_list.hpp"
#include "mps/operators/divergence.hpp"
#include "mps/operators/gradient.hpp"
#include "mps/operators/laplacian.hpp"
#include "mps/operators/number_density.hpp"

using mps::kernels::Cubic;
using mps::kernels::Koshizuka;

namespace {

template <int D>
struct Patch {
  mps::VecField<D> x;
  std::vector<std::size_t> interior;  // fully supported particles
  mps::neighbors::NeighborList nl;
};

template <int D, class K>
Patch<D> make_patch(const K& w, double l0, double jitter = 0.0) {
  const int m = static_cast<int>(std::ceil(w.radius() / l0));
  const int side = 2 * m + 5;
  const int count = D == 2 ? side * side : side * side * side;
  const mps::Vec<D> origin = mps::Vec<D>::Constant(0.3);  // away from 0: tests translation invariance
  Patch<D> p;
  p.x.resize(D, count);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-jitter * l0, jitter * l0);
  for (int i = 0; i < count; ++i) {
    int rest = i;
    bool inner = true;
    for (int d = 0; d < D; ++d) {
      const int k = rest % side;
      rest /= side;
      p.x(d, i) = origin[d] + k * l0 + u(rng);
      inner = inner && k >= m && k < side - m;
    }
    if (inner) p.interior.push_back(static_cast<std::size_t>(i));
  }
  const mps::Vec<D> lo = p.x.rowwise().minCoeff().array() - l0, hi = p.x.rowwise().maxCoeff().array() + l0;
  mps::neighbors::CellList<D> cells(lo, hi, w.radius());
  cells.build(p.x);
  cells.neighbor_list(p.x, w.radius(), p.nl);
  return p;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("operators are exact on the lattice for linear and quadratic fields", "[operators]",
                       ((int D, class K), D, K), (2, Cubic<double>), (3, Cubic<double>), (2, Koshizuka<double>),
                       (3, Koshizuka<double>)) {
  const double l0 = 0.01;
  for (double ratio : {2.1, 3.1, 4.0}) {
    INFO("D = " << D << ", re/l0 = " << ratio);
    const K w(ratio * l0);
    const auto ref = mps::kernels::lattice_reference<D>(w, l0);
    const auto patch = make_patch<D>(w, l0);
    const auto& x = patch.x;
    REQUIRE(!patch.interior.empty());
    const mps::operators::Context<D, double, K> c{x, patch.nl, w, ref.n0, ref.lambda};

    mps::ScalarField<> n;
    mps::operators::number_density(c, n);
    for (auto i : patch.interior) CHECK(n[Eigen::Index(i)] == Approx(ref.n0).epsilon(1e-12));

    // Linear scalar field phi = a.x + b.
    mps::Vec<D> a;
    for (int d = 0; d < D; ++d) a[d] = 1.5 - 0.7 * d;
    const mps::ScalarField<> phi = ((a.transpose() * x).array() + 4.0).transpose();
    mps::VecField<D> g, gmin;
    mps::operators::gradient(c, phi, g);
    mps::operators::gradient_min(c, phi, gmin);
    for (auto i : patch.interior) {
      CHECK((g.col(Eigen::Index(i)) - a).norm() <= 1e-11 * a.norm());
      // Minimum form: the extra term (phi_i - phi_hat) sum r_ij W/r^2 vanishes on
      // the symmetric lattice, so it is exact too.
      CHECK((gmin.col(Eigen::Index(i)) - a).norm() <= 1e-11 * a.norm());
    }

    // Quadratic field |x|^2: Laplacian = 2D.
    const mps::ScalarField<> q = x.colwise().squaredNorm().transpose().array();
    mps::ScalarField<> lap;
    mps::operators::laplacian(c, q, lap);
    for (auto i : patch.interior) CHECK(lap[Eigen::Index(i)] == Approx(2.0 * D).epsilon(1e-11));

    // Vector Laplacian of u = (|x|^2, 3|x|^2, ...) gives (2D, 6D, ...).
    mps::VecField<D> uq(D, x.cols()), lapu;
    for (int d = 0; d < D; ++d) uq.row(d) = (1.0 + 2.0 * d) * x.colwise().squaredNorm();
    mps::operators::laplacian(c, uq, lapu);
    for (auto i : patch.interior)
      for (int d = 0; d < D; ++d) CHECK(lapu(d, Eigen::Index(i)) == Approx(2.0 * D * (1.0 + 2.0 * d)).epsilon(1e-11));

    // Linear vector field u = A x + c: divergence = trace(A).
    Eigen::Matrix<double, D, D> A;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) A(r, c) = 0.3 * r - 0.9 * c + (r == c ? 2.0 : 0.0);
    const mps::VecField<D> u = (A * x).colwise() + mps::Vec<D>::Constant(2.0);
    mps::ScalarField<> div;
    mps::operators::divergence(c, u, div);
    for (auto i : patch.interior) CHECK(div[Eigen::Index(i)] == Approx(A.trace()).epsilon(1e-11));
  }
}

TEST_CASE("operators are not exact on a jittered lattice (the exactness test can fail)", "[operators]") {
  const Cubic<double> w(3.1 * 0.01);
  const auto ref = mps::kernels::lattice_reference<2>(w, 0.01);
  const auto patch = make_patch<2>(w, 0.01, 0.2);
  const mps::ScalarField<> q = patch.x.colwise().squaredNorm().transpose().array();
  mps::ScalarField<> lap;
  const mps::operators::Context<2, double, Cubic<double>> c{patch.x, patch.nl, w, ref.n0, ref.lambda};
  mps::operators::laplacian(c, q, lap);
  double worst = 0;
  for (auto i : patch.interior) worst = std::max(worst, std::abs(lap[Eigen::Index(i)] - 4.0));
  CHECK(worst > 1e-3);
}

TEST_CASE("one-pass minimum gradient equals the gradient about phi_hat found first", "[operators]") {
  // A jittered lattice and a field with a sharp local minimum, so that phi_hat
  // differs from phi_i and the shift term (phi_hat - phi_i) sum w r / r^2 is not small.
  const Cubic<double> w(3.1 * 0.01);
  const auto ref = mps::kernels::lattice_reference<2>(w, 0.01);
  const auto patch = make_patch<2>(w, 0.01, 0.2);
  const auto& x = patch.x;
  mps::ScalarField<> phi(x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) phi[i] = 5000.0 + 900.0 * std::sin(300.0 * x(0, i)) * std::cos(170.0 * x(1, i));
  const mps::operators::Context<2, double, Cubic<double>> c{x, patch.nl, w, ref.n0, ref.lambda};
  mps::VecField<2> gmin;
  mps::operators::gradient_min(c, phi, gmin);
  const double re2 = w.radius() * w.radius();
  double largest_shift = 0;
  for (auto i : patch.interior) {
    // Brute force: phi_hat over the neighbours within re, then the plain sum about it.
    double hat = phi[Eigen::Index(i)];
    for (auto j : patch.nl[i])
      if ((x.col(j) - x.col(Eigen::Index(i))).squaredNorm() < re2) hat = std::min(hat, phi[j]);
    mps::operators::GradientSum<2, double> g{phi, hat};
    c.for_each_pair(i, mps::operators::All{}, g);
    const mps::Vec<2> expect = mps::operators::gradient_scale<2>(ref.n0) * g.sum;
    CHECK((gmin.col(Eigen::Index(i)) - expect).norm() <= 1e-12 * (expect.norm() + phi.maxCoeff() / 0.01));
    largest_shift = std::max(largest_shift, phi[Eigen::Index(i)] - hat);
  }
  CHECK(largest_shift > 100.0);  // the minimum form is exercised
}

TEST_CASE("filters: targets get a value, only admitted neighbours contribute", "[operators]") {
  const Cubic<double> w(2.1 * 0.01);
  const auto patch = make_patch<2>(w, 0.01);
  const auto ref = mps::kernels::lattice_reference<2>(w, 0.01);
  const mps::operators::Context<2, double, Cubic<double>> c{patch.x, patch.nl, w, ref.n0, ref.lambda};
  const auto even = [](std::size_t i) { return i % 2 == 0; };
  mps::ScalarField<> n_all, n_even, n_from_even;
  mps::operators::number_density(c, n_all);
  mps::operators::number_density(c, n_even, even, even);
  mps::operators::number_density(c, n_from_even, mps::operators::All{}, even);
  for (auto i : patch.interior) {
    const auto k = Eigen::Index(i);
    if (i % 2) CHECK(n_even[k] == 0.0);
    else CHECK(n_even[k] < n_all[k]);
    // Every particle is a target here; only even neighbours count, so the
    // even and odd sums add up to the full number density.
    double n_odd = 0;
    c.for_each_pair(i, [](std::size_t j) { return j % 2 == 1; }, [&](const auto& p) { n_odd += p.w; });
    CHECK(n_from_even[k] + n_odd == Approx(n_all[k]).epsilon(1e-14));
  }
  CHECK(n_all[Eigen::Index(patch.interior.front())] == Approx(ref.n0));
}

TEST_CASE("pair visits stop at the kernel radius although the list holds a skin", "[operators]") {
  // The solver's Verlet list holds pairs up to re + skin; every operator must
  // still see exactly the pairs closer than re (compared with brute force).
  const double l0 = 0.01;
  const Cubic<double> w(3.1 * l0);
  const auto ref = mps::kernels::lattice_reference<2>(w, l0);
  const auto patch = make_patch<2>(w, l0, 0.2);
  mps::neighbors::CellList<2> cells(patch.x.rowwise().minCoeff().array() - l0, patch.x.rowwise().maxCoeff().array() + l0,
                                    w.radius() + 0.4 * l0);
  cells.build(patch.x);
  mps::neighbors::NeighborList skin;
  cells.neighbor_list(patch.x, w.radius() + 0.4 * l0, skin);
  const mps::operators::Context<2, double, Cubic<double>> exact{patch.x, patch.nl, w, ref.n0, ref.lambda};
  const mps::operators::Context<2, double, Cubic<double>> with_skin{patch.x, skin, w, ref.n0, ref.lambda};
  REQUIRE(skin.pairs() > patch.nl.pairs());
  for (std::size_t i = 0; i < skin.size(); ++i) {
    std::size_t a = 0, b = 0;
    exact.for_each_pair(i, mps::operators::All{}, [&](const auto&) { ++a; });
    with_skin.for_each_pair(i, mps::operators::All{}, [&](const auto& p) {
      ++b;
      CHECK(p.r2 < w.radius() * w.radius());
    });
    CHECK(a == b);
  }
}

#include "mps/core/particles.hpp"
#include "mps/geometry/lattice.hpp"
#include "mps/probes/pressure_sensor.hpp"

TEST_CASE("pressure sensor: exact for a linear pressure field, on a one-sided wall face too", "[probes]") {
  // Fluid on a lattice to the left of a wall face at x = 0.2 m, with the
  // pressure p = 1000 + 2000 x - 9810 y (a hydrostatic field with a tilt).
  const double l0 = 0.01;
  const Cubic<double> w(3.1 * l0);
  const auto ref = mps::kernels::lattice_reference<2>(w, l0);
  mps::Particles<2> P;
  P.add(mps::geometry::fill_box<2, double>(mps::Vec<2>(0, 0), mps::Vec<2>(0.2, 0.3), l0), mps::Kind::Fluid);
  for (Eigen::Index i = 0; i < P.x.cols(); ++i) P.p[i] = 1000 + 2000 * P.x(0, i) - 9810 * P.x(1, i);
  auto exact = [](double x, double y) { return 1000 + 2000 * x - 9810 * y; };
  std::vector<mps::Index> all(P.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = mps::Index(i);
  for (double y : {0.05, 0.12, 0.2}) {
    const mps::Vec<2> face(0.2, y), inside(0.1, y);
    CHECK(mps::probes::interpolated_pressure(P, w, face, ref.n0, all) == Approx(exact(0.2, y)).epsilon(1e-10));
    CHECK(mps::probes::interpolated_pressure(P, w, inside, ref.n0, all) == Approx(exact(0.1, y)).epsilon(1e-10));
  }
  // A face: the mean of a linear field over the segment is its value at the middle.
  const double face = mps::probes::face_pressure(P, w, mps::Vec<2>(0.2, 0.115), mps::Vec<2>(0.2, 0.205), l0, ref.n0,
                                                   mps::Vec<2>(-1, 0));
  CHECK(face == Approx(exact(0.2, 0.16)).epsilon(1e-10));
  // Dry: no fluid within re reads 0; the plain wall-particle mean is not exact (the test can fail).
  CHECK(mps::probes::interpolated_pressure(P, w, mps::Vec<2>(0.5, 0.1), ref.n0, all) == 0.0);
  double shepard = 0, sw = 0;
  for (Eigen::Index i = 0; i < P.x.cols(); ++i) {
    const double wi = w((P.x.col(i) - mps::Vec<2>(0.2, 0.12)).norm());
    shepard += wi * P.p[i], sw += wi;
  }
  CHECK(std::abs(shepard / sw - exact(0.2, 0.12)) > 10.0);
}

TEST_CASE("pressure sensor: a face whose pressure rises towards it reads the wall's side too", "[probes]") {
  // Still water over a bed at y = 0: p = rho g (H - y), a gradient normal to
  // the face, so every fluid particle's pressure is below the face's value and
  // the fluid alone cannot bound it. The first wall layer (y = -l0/2) carries
  // the pressure the fluid-extrapolated boundary gives it, rho g (H + l0/2);
  // a dummy layer under it carries 0 (dummies bound nothing).
  const double l0 = 0.01, rho_g = 1000 * 9.81, H = 0.2;
  const Cubic<double> w(3.1 * l0);
  const auto ref = mps::kernels::lattice_reference<2>(w, l0);
  mps::Particles<2> P;
  P.add(mps::geometry::fill_box<2, double>(mps::Vec<2>(0, 0), mps::Vec<2>(0.3, H), l0), mps::Kind::Fluid);
  const auto walls = P.size();
  P.add(mps::geometry::fill_box<2, double>(mps::Vec<2>(0, -l0), mps::Vec<2>(0.3, 0), l0), mps::Kind::Wall);
  const auto dummies = P.size();
  P.add(mps::geometry::fill_box<2, double>(mps::Vec<2>(0, -2 * l0), mps::Vec<2>(0.3, -l0), l0), mps::Kind::Dummy);
  const auto set_walls = [&](double p_wall) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      const auto c = Eigen::Index(i);
      P.p[c] = i < walls ? rho_g * (H - P.x(1, c)) : i < dummies ? p_wall : 0.0;
    }
  };
  const mps::Vec<2> a(0.1, 0), b(0.2, 0), up(0, 1);
  set_walls(rho_g * (H + l0 / 2));
  CHECK(mps::probes::face_pressure(P, w, a, b, l0, ref.n0, up) == Approx(rho_g * H).epsilon(1e-10));
  // The wall particles bound the fit; they do not enter it.
  set_walls(1e7);
  CHECK(mps::probes::face_pressure(P, w, a, b, l0, ref.n0, up) == Approx(rho_g * H).epsilon(1e-10));
  // A wall at 0 (as a dry one reads) leaves the fluid's own bounds: the
  // reading stops at the lowest fluid row's pressure, l0/2 above the face.
  set_walls(0.0);
  CHECK(mps::probes::face_pressure(P, w, a, b, l0, ref.n0, up) == Approx(rho_g * (H - l0 / 2)).epsilon(1e-10));
  // Wall particles in front of the face's plane (here: the face lowered
  // under the wall layer, normal up) are not behind it and bound nothing.
  set_walls(1e7);
  const mps::Vec<2> below(0, -l0);
  CHECK(mps::probes::face_pressure(P, w, mps::Vec<2>(a + below), mps::Vec<2>(b + below), l0, ref.n0, up) ==
        Approx(rho_g * (H - l0 / 2)).epsilon(1e-10));
}

TEST_CASE("pressure sensor: a face reads the fluid in front of it, not the water over its edge", "[probes]") {
  // The front face x = 0.2 m (normal +x) of a block 0.15 m high: water in
  // front of it, x in [0.2, 0.4], with a linear field, and a layer over the
  // block's top, x in [0, 0.2], z in [0.15, 0.3], at a pressure of its own
  // (here 0, as in a layer running over the edge).
  const double l0 = 0.01;
  const Cubic<double> w(3.1 * l0);
  const auto ref = mps::kernels::lattice_reference<2>(w, l0);
  mps::Particles<2> P;
  P.add(mps::geometry::fill_box<2, double>(mps::Vec<2>(0.2, 0), mps::Vec<2>(0.4, 0.3), l0), mps::Kind::Fluid);
  const auto front = P.size();
  P.add(mps::geometry::fill_box<2, double>(mps::Vec<2>(0, 0.15), mps::Vec<2>(0.2, 0.3), l0), mps::Kind::Fluid);
  auto field = [](double x, double z) { return 3000 - 500 * x - 9810 * z; };
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto c = Eigen::Index(i);
    P.p[c] = i < front ? field(P.x(0, c), P.x(1, c)) : 0.0;
  }
  for (double z : {0.135, 0.14, 0.145}) {  // the layer over the edge within re = 3.1 cm
    const mps::Vec<2> at(0.2, z);
    CHECK(mps::probes::face_pressure(P, w, at, at, l0, ref.n0, mps::Vec<2>(1, 0)) == Approx(field(0.2, z)).epsilon(1e-10));
    // Without the face's side, the layer over the edge pulls the reading down.
    CHECK(mps::probes::face_pressure(P, w, at, at, l0, ref.n0, mps::Vec<2>(0, 0)) < field(0.2, z) - 100);
  }
  // A face segment across the edge's height is the mean of the field over it.
  CHECK(mps::probes::face_pressure(P, w, mps::Vec<2>(0.2, 0.05), mps::Vec<2>(0.2, 0.14), l0, ref.n0, mps::Vec<2>(2, 0)) ==
        Approx(field(0.2, 0.095)).epsilon(1e-10));
  // A normal that is not normal to the face is an error.
  CHECK_THROWS_AS(mps::probes::face_pressure(P, w, mps::Vec<2>(0.2, 0.05), mps::Vec<2>(0.2, 0.14), l0, ref.n0,
                                             mps::Vec<2>(1, 1)),
                  mps::InvalidArgument);
}
