// The semi-implicit (pressure Poisson) scheme: the assembled matrix is the MPS
// Laplacian (exact for a quadratic field on the lattice), symmetric and
// positive definite, its solve reaches the set tolerance, still water holds
// its hydrostatic pressure, and a solve that cannot converge stops the run
// with the documented error.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>

#include <cmath>
#include <filesystem>
#include <limits>

#include "mps/mps.hpp"

namespace {

using Model = mps::semi_implicit_model<2>;

mps::Solver<Model> still_tank(double l0, double compressibility = 1e-9, int max_iterations = 2000) {
  const mps::geometry::DamBreak<double> tank{.tank_length = 0.4, .tank_height = 0.36, .column_length = 0.4,
                                             .column_height = 0.3};
  mps::Parameters<Model> p;
  p.spacing = l0;
  p.pressure.compressibility = compressibility;
  p.pressure.max_iterations = max_iterations;
  auto particles = tank.prepare(p);
  return mps::Solver<Model>(std::move(particles), p);
}

}  // namespace

TEST_CASE("PPE matrix: the MPS Laplacian, exact for |x|^2 on interior rows, symmetric positive definite",
          "[pressure][implicit]") {
  const double l0 = 0.02, dt = 1e-3;
  auto sim = still_tank(l0, 0.0);  // no compressibility term: the rows are the Laplacian alone
  auto& s = sim.state();
  s.pressure.update(s, dt);
  const auto& A = s.pressure.matrix();
  const auto& rows = s.pressure.rows();
  REQUIRE(A.rows() == Eigen::Index(rows.size()));
  const auto& P = s.particles;
  // q = |x|^2: sum_j w_ij (q_i - q_j) = -(lambda n0 / 2d) <lap q> = -(lambda n0 / 2d) 2d = -lambda n0 for a
  // row whose whole support is unknowns (interior fluid, away from surface and walls).
  Eigen::VectorXd q(A.rows());
  for (Eigen::Index k = 0; k < A.rows(); ++k) q[k] = P.x.col(rows[std::size_t(k)]).squaredNorm();
  const Eigen::VectorXd Aq = A * q;
  const double re = s.kernel.radius();
  int interior = 0;
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    const auto x = P.x.col(rows[std::size_t(k)]);
    if (P.kind[rows[std::size_t(k)]] != mps::Kind::Fluid || x[0] < re || x[0] > 0.4 - re || x[1] < re ||
        x[1] > 0.3 - re - 3 * l0)  // a free-surface neighbour is a Dirichlet node
      continue;
    ++interior;
    CHECK(Aq[k] == Approx(-s.reference.lambda * s.reference.n0).epsilon(1e-10));
  }
  CHECK(interior > 20);
  // Symmetric to the last bit (w_ij = w_ji), positive diagonal, diagonally
  // dominant, and definite (smallest eigenvalue > 0: CG applies).
  const Eigen::SparseMatrix<double> At = A.transpose();
  CHECK((Eigen::SparseMatrix<double>(A) - At).norm() == 0.0);
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    double diag = 0, off = 0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor, int>::InnerIterator it(A, k); it; ++it)
      (it.col() == k ? diag : off) += std::abs(it.value());
    CHECK(diag > 0);
    CHECK(off <= diag * (1 + 1e-12));
  }
  const Eigen::MatrixXd dense = Eigen::MatrixXd(Eigen::SparseMatrix<double>(A));
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense, Eigen::EigenvaluesOnly).eigenvalues()[0];
  INFO("smallest eigenvalue " << smallest << ", " << A.rows() << " rows");
  CHECK(smallest > 0);
}

TEST_CASE("PPE solve: a Poisson problem with a known solution is solved to the set tolerance", "[pressure][implicit]") {
  auto sim = still_tank(0.02);
  auto& s = sim.state();
  s.pressure.update(s, 1e-3);
  const auto& A = s.pressure.matrix();
  Eigen::VectorXd exact(A.rows());
  for (Eigen::Index k = 0; k < A.rows(); ++k) exact[k] = 1000 + 37.0 * std::sin(0.37 * double(k));
  const Eigen::VectorXd b = A * exact;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double, Eigen::RowMajor, int>, Eigen::Lower | Eigen::Upper,
                           Eigen::DiagonalPreconditioner<double>>
      cg(A);
  cg.setTolerance(s.pressure.prm.tolerance);
  const Eigen::VectorXd x = cg.solve(b);
  REQUIRE(cg.info() == Eigen::Success);
  CHECK((A * x - b).norm() / b.norm() <= s.pressure.prm.tolerance);
  CHECK((x - exact).norm() / exact.norm() < 1e-5);
}

TEST_CASE("semi-implicit MPS: still water holds the hydrostatic pressure", "[pressure][implicit]") {
  // 1 m x 0.5 m at l0 = 0.02 m, C = 0.1. Targets: bed-row pressure over
  // t in [0.5, 1] s within 2 % of rho g (H - l0/2) (the row's depth), its
  // standard deviation within 3 % of rho g H. Nearly incompressible
  // (alpha = 1e-9 1/Pa) the first step is hydrostatic already; with the
  // default alpha = 1 / (rho0 c0^2) the fluid must first compress by about
  // alpha p / gamma (1 % at the bed) to hold the pressure, and the start
  // overshoots (to about 1.3 rho g H in the first 0.05 s) before it settles.
  const bool incompressible = GENERATE(true, false);
  const double H = 0.5, l0 = 0.02, rho_g = 1000 * 9.81;
  const mps::geometry::DamBreak<double> tank{.tank_length = 1.0, .tank_height = 0.6, .column_length = 1.0,
                                             .column_height = H};
  mps::Parameters<Model> p;
  p.spacing = l0;
  p.integrator.courant = 0.1;
  if (incompressible) p.pressure.compressibility = 1e-9;
  auto particles = tank.prepare(p);
  mps::Solver<Model> sim(std::move(particles), p);
  double sum = 0, sum2 = 0, first = 0;
  long n = 0;
  auto bed_pressure = [&](const auto& s) {
    const auto& P = s.particles();
    double bed = 0;
    int count = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == mps::Kind::Fluid && P.x(1, Eigen::Index(i)) < l0) bed += P.p[Eigen::Index(i)], ++count;
    return bed / count;
  };
  sim.every(0, [&](const auto& s) {
    if (s.steps() == 1) first = bed_pressure(s);
  });
  sim.every(0.01, [&](const auto& s) {
    if (s.time() < 0.5) return;
    const double bed = bed_pressure(s);
    sum += bed, sum2 += bed * bed, ++n;
  });
  sim.run_until(1.0);
  const double mean = sum / double(n), std = std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
  INFO((incompressible ? "alpha = 1e-9 1/Pa: " : "default alpha: ") << "bed pressure mean " << mean << " Pa, std " << std << " Pa, first step " << first << " Pa; rho g (H - l0/2) = "
                            << rho_g * (H - l0 / 2) << " Pa; " << sim.steps() << " steps, "
                            << sim.state().pressure.mean_iterations() << " CG iterations per step");
  CHECK(std::abs(mean - rho_g * (H - l0 / 2)) < 0.02 * rho_g * H);
  CHECK(std < 0.03 * rho_g * H);
  if (incompressible) CHECK(std::abs(first - rho_g * (H - l0 / 2)) < 0.05 * rho_g * H);  // hydrostatic at once
  CHECK(sim.steps() < 300);  // the flow-speed step: ~100 x fewer steps than WC-MPS's sound-speed step
  CHECK(sim.particles().count(mps::Kind::Fluid) == sim.initial_fluid_count());
}

TEST_CASE("semi-implicit MPS: a solve that cannot converge stops the run, naming iterations and residual",
          "[pressure][implicit]") {
  auto sim = still_tank(0.02, 1e-9, 1);
  CHECK_THROWS_WITH(sim.step(), Catch::Contains("pressure Poisson equation not solved at step 0") &&
                                    Catch::Contains("1 conjugate-gradient iterations (cap 1)") &&
                                    Catch::Contains("relative residual"));
}

TEST_CASE("semi-implicit MPS: the compressibility is the equation of state's unless given", "[pressure][implicit]") {
  // Unset (NaN), alpha = 1 / (rho0 c0^2) with the c0 the case chose; a given
  // value is used as it is, and a value outside [0, 1e-3] 1/Pa is refused.
  const auto sim = still_tank(0.02, std::numeric_limits<double>::quiet_NaN());
  const double rho0 = sim.parameters().eos.density, c0 = sim.parameters().eos.sound_speed;
  REQUIRE(std::isfinite(c0));
  CHECK(sim.state().pressure.compressibility() == Approx(1 / (rho0 * c0 * c0)).epsilon(1e-14));
  CHECK(still_tank(0.02, 2.5e-7).state().pressure.compressibility() == 2.5e-7);
  CHECK(std::isnan(mps::Parameters<Model>{}.pressure.compressibility));
  mps::pressure::SemiImplicitParameters bad;
  bad.compressibility = -1e-9;
  CHECK_THROWS_WITH(mps::pressure::SemiImplicit(bad), Catch::Contains("artificial compressibility (alpha) [1/Pa] = -1e-09"));
}

TEST_CASE("semi-implicit MPS: its artificial viscosity acts, with the equation of state's c0", "[pressure][implicit]") {
  // The scheme has no signal speed, but its artificial viscosity is
  // nu_art = alpha c0 l0 / (2 (D + 2)) with the equation of state's c0, as in
  // WC-MPS: it enters the viscous step bound and damps the velocities (until
  // 2026-12-18 it took the scheme's signal speed, 0, and alpha did nothing).
  const mps::Parameters<Model> defaults;
  CHECK(defaults.integrator.artificial_viscosity == mps::pressure::SemiImplicit::recommended_artificial_viscosity);
  CHECK(defaults.integrator.shifting == mps::pressure::SemiImplicit::recommended_shifting);
  CHECK(defaults.pressure.diffusion == 0.6);
  const double l0 = 0.02, H = 0.3, U = 1;
  auto shear = [&](double alpha, double courant = 0.01) {
    const mps::geometry::DamBreak<double> tank{.tank_length = 0.4, .tank_height = 0.36, .column_length = 0.4,
                                               .column_height = H};
    mps::Parameters<Model> p;
    p.spacing = l0;
    p.integrator.artificial_viscosity = alpha;
    p.integrator.courant = courant;  // 0.01: dt = C l0 / U, below the viscous bound with alpha = 1
    auto particles = tank.prepare(p);
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles.kind[i] == mps::Kind::Fluid)
        particles.u(0, Eigen::Index(i)) = U * std::sin(M_PI * particles.x(1, Eigen::Index(i)) / H);
    return mps::Solver<Model>(std::move(particles), p);
  };
  auto still = shear(0), viscous = shear(1);
  const double c0 = viscous.parameters().eos.sound_speed, nu_art = c0 * l0 / 8;
  const double bound = 0.125 * l0 * l0 / (1e-6 + nu_art);
  const double dt = still.integrator().time_step(still.state());
  CHECK(dt == Approx(0.01 * l0 / U).epsilon(1e-3));
  CHECK(viscous.integrator().time_step(viscous.state()) == Approx(dt));  // dt < bound: the same step
  REQUIRE(dt < bound);
  auto kinetic = [](const auto& sim) {
    const auto& P = sim.particles();
    double e = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == mps::Kind::Fluid) e += P.u.col(Eigen::Index(i)).squaredNorm();
    return e;
  };
  const double e0 = kinetic(still);
  still.step();
  viscous.step();
  // The decay of sin(pi y / H) under nu_art in one step: 2 nu_art (pi/H)^2 dt
  // of the kinetic energy (continuum, interior; the free surface's
  // incomplete Laplacian and the pressure's response change it by a part).
  const double expected = 2 * nu_art * (M_PI / H) * (M_PI / H) * dt;
  const double extra = (kinetic(still) - kinetic(viscous)) / e0;
  INFO("c0 = " << c0 << " m/s, nu_art = " << nu_art << " m^2/s, dt = " << dt << " s; kinetic energy lost to alpha "
               << extra << ", continuum " << expected);
  CHECK(extra > 0.5 * expected);
  CHECK(extra < 2 * expected);
  // At rest with C = 1 the fall over l0 (C sqrt(l0 / g)) allows 0.045 s; with
  // alpha = 1 the viscous bound is the step.
  for (const double alpha : {0.0, 1.0}) {
    auto sim = shear(alpha, 1.0);
    sim.state().particles.u.setZero();
    CHECK(sim.integrator().time_step(sim.state()) == Approx(alpha > 0 ? bound : std::sqrt(l0 / 9.81)));
  }
}

TEST_CASE("semi-implicit MPS: the density diffusion is zero for hydrostatic pressure, conserves, restarts exactly",
          "[pressure][implicit]") {
  // The pair term [p_j - p_i - rho0 g.r_ij] w_ij vanishes for p = rho0 g (H - y)
  // and is antisymmetric, so the rates of the fluid rows sum to zero; the
  // offset dn it builds up is state, saved and restored by a checkpoint.
  auto sim = still_tank(0.02, std::numeric_limits<double>::quiet_NaN());
  auto prm = sim.parameters();
  prm.pressure.diffusion = 0.6;
  prm.integrator.shifting = 0.01;
  const mps::geometry::DamBreak<double> tank{.tank_length = 0.4, .tank_height = 0.36, .column_length = 0.4,
                                             .column_height = 0.3};
  auto make = [&] { return mps::Solver<Model>(tank.prepare(prm), prm); };
  auto a = make();
  a.step();
  const auto& scheme = a.state().pressure;
  const auto& P = a.particles();
  const auto& rows = scheme.rows();
  const double rho_g = 1000 * 9.81, H = 0.3;
  Eigen::VectorXd hydro(Eigen::Index(rows.size())), wavy(hydro.size());
  int fluid_rows = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double y = P.x(1, rows[k]), x = P.x(0, rows[k]);
    hydro[Eigen::Index(k)] = rho_g * (H - y);
    wavy[Eigen::Index(k)] = rho_g * (H - y) * (1 + 0.1 * std::sin(40 * x) * std::cos(30 * y));
    fluid_rows += P.kind[std::size_t(rows[k])] == mps::Kind::Fluid && scheme.row_is_unknown(k);
  }
  std::vector<double> r_hydro, r_wavy;
  scheme.diffusion_rates(a.state(), hydro, r_hydro);
  scheme.diffusion_rates(a.state(), wavy, r_wavy);
  double max_hydro = 0, max_wavy = 0, sum = 0, sum_abs = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    max_hydro = std::max(max_hydro, std::abs(r_hydro[k]));
    max_wavy = std::max(max_wavy, std::abs(r_wavy[k]));
    sum += r_wavy[k];
    sum_abs += std::abs(r_wavy[k]);
  }
  INFO(fluid_rows << " fluid unknowns; max rate, hydrostatic " << max_hydro << " 1/s, perturbed " << max_wavy
                  << " 1/s; sum " << sum << " of " << sum_abs);
  REQUIRE(fluid_rows > 100);
  REQUIRE(max_wavy > 0);
  CHECK(max_hydro < 1e-12 * max_wavy);
  CHECK(std::abs(sum) < 1e-12 * sum_abs);

  const auto dir = std::filesystem::temp_directory_path() / "mps_test_implicit_diffusion";
  std::filesystem::create_directories(dir);
  a.run_until(0.05);
  a.save_checkpoint(dir / "a.mpsc");
  a.run_until(0.1);
  CHECK(a.state().dn.cwiseAbs().maxCoeff() > 0);  // the offset is there, so the restart must carry it
  auto b = make();
  b.restore(dir / "a.mpsc");
  b.run_until(0.1);
  CHECK(b.steps() == a.steps());
  CHECK((b.particles().x.array() == a.particles().x.array()).all());
  CHECK((b.particles().p.array() == a.particles().p.array()).all());
  CHECK((b.state().dn.array() == a.state().dn.array()).all());
  std::filesystem::remove_all(dir);
}
