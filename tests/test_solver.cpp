// The composed WC-MPS solver: still water, composition, parameter validation,
// the wall and dummy particles' n and p as the water and a gate move, and the
// run-time stops (Jafari Nodoushan et al. 2015, sec. 5-6).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <array>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mps/mps.hpp"

namespace {

using Params = mps::Parameters<mps::model<2>>;

// A tank holding a column of water; the same description as the examples.
mps::geometry::DamBreak<double> column(double length, double height, double tank_length) {
  return {.tank_length = tank_length, .tank_height = 1.2 * height, .column_length = length, .column_height = height};
}

template <class Model = mps::model<2>>
mps::Parameters<Model> params_for(const mps::geometry::DamBreak<double>& d, double l0) {
  mps::Parameters<Model> p;
  p.spacing = l0;
  p.expected_max_speed = d.expected_max_speed(9.81);
  p.eos.sound_speed = 10 * p.expected_max_speed;
  return p;
}

template <class Model = mps::model<2>>
mps::Solver<Model> make(const mps::geometry::DamBreak<double>& d, double l0, mps::Parameters<Model> p) {
  return mps::Solver<Model>(d.build(l0, Model::boundary::layers(p.re_over_l0 * l0, l0)), p);
}

constexpr mps::boundary::Layers three_dummies{.wall = 1, .dummy = 3};

// A 0.1 m x 0.1 m column in a 0.3 m tank at l0 = 0.01 m, and a plate of five
// wall particles standing on the bed at x (moving wall 1), in a domain with
// room for it to rise.
struct PlateCase {
  mps::geometry::DamBreak<double> d = column(0.1, 0.1, 0.3);
  double l0 = 0.01;
  std::vector<mps::Vec<2>> plate;
  Params p = params_for(d, l0);

  explicit PlateCase(double x) {
    for (int k = 0; k < 5; ++k) plate.push_back(mps::Vec<2>(x, (k + 0.5) * l0));
    p.domain_lo = mps::Vec<2>(-0.1, -0.1);
    p.domain_hi = mps::Vec<2>(0.5, 1.0);
  }
  [[nodiscard]] mps::Particles<2> particles() const {
    auto parts = d.build(l0, three_dummies);
    parts.add(plate, mps::Kind::Wall, 1);
    return parts;
  }
};

// Checks every solid particle's n and p against the formulas summed over all
// particles at the current positions (WallAndDummy: a wall's n is the sum of
// w over every particle within re and p the EOS's, 0 on the free surface and
// clamped at 0; a dummy's p is the mean of the walls within re); returns how
// many walls had fluid within re and how many dummies read p > 0.
struct SolidCount {
  int wet_walls = 0, loaded_dummies = 0;
};
template <class St>
SolidCount check_solid_formulas(const St& s, long step) {
  const auto& P = s.particles;
  const double re = s.kernel.radius(), n0 = s.reference.n0;
  const auto within = [&](std::size_t i, auto take) {
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < P.size(); ++j)
      if (j != i && take(j) && (P.x.col(Eigen::Index(j)) - P.x.col(Eigen::Index(i))).norm() < re) out.push_back(j);
    return out;
  };
  SolidCount counted;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto k = Eigen::Index(i);
    INFO("step " << step << ", particle id " << P.id[i] << " (" << mps::to_string(P.kind[i]) << ") at ("
                 << P.x.col(k).transpose() << ") m");
    if (P.kind[i] == mps::Kind::Wall) {
      double n = 0;
      bool wet = false;
      for (const std::size_t j : within(i, [](std::size_t) { return true; })) {
        n += s.kernel((P.x.col(Eigen::Index(j)) - P.x.col(k)).norm());
        wet = wet || P.kind[j] == mps::Kind::Fluid;
      }
      const double eos = s.eos.pressure(n / n0);
      CHECK(P.n[k] == Approx(n).epsilon(1e-12));
      CHECK(P.p[k] == Approx(s.free_surface.is_surface(n, n0) ? 0.0 : std::max(0.0, eos)).margin(1e-6));
      counted.wet_walls += wet;
    } else if (P.kind[i] == mps::Kind::Dummy) {
      double sum = 0;
      const auto walls = within(i, [&](std::size_t j) { return P.kind[j] == mps::Kind::Wall; });
      for (const std::size_t j : walls) sum += P.p[Eigen::Index(j)];
      CHECK(P.p[k] == Approx(walls.empty() ? 0.0 : sum / double(walls.size())).margin(1e-6));
      counted.loaded_dummies += P.p[k] > 0;
    }
  }
  return counted;
}

double mean_fluid_speed(const mps::Particles<2>& P) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == mps::Kind::Fluid) {
      s += P.u.col(Eigen::Index(i)).norm();
      ++n;
    }
  return s / double(n);
}

}  // namespace

TEST_CASE("hydrostatic tank comes to rest with the hydrostatic bed pressure", "[solver][physics][heavy]") {
  // 1 m x 0.5 m of water at l0 = 0.02 m (coarse; the example's finer runs are in
  // the validation report). Acceptance: after 1 s the mean fluid speed is
  // below 1 % of sqrt(g H); no fluid particle outside the tank; the bed-row
  // pressure within 5 % of rho g H. The bed pressure carries the column's slow
  // breathing oscillation (period ~0.3 s, +-10 %), so it is averaged over
  // t in [0.5, 1] s, which spans more than one period.
  const double H = 0.5, W = 1.0, l0 = 0.02, g = 9.81, rho = 1000;
  const auto d = column(W, H, W);
  auto sim = make(d, l0, params_for(d, l0));
  const std::size_t fluid0 = sim.particles().count(mps::Kind::Fluid);
  double p_sum = 0;
  long p_n = 0;
  sim.every(0.01, [&](const auto& s) {
    if (s.time() < 0.5) return;
    const auto& P = s.particles();
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == mps::Kind::Fluid && P.x(1, Eigen::Index(i)) < l0) {
        sum += P.p[Eigen::Index(i)];
        ++n;
      }
    p_sum += sum / n;
    ++p_n;
  });
  sim.run_until(1.0);
  const auto& P = sim.particles();
  CHECK(P.count(mps::Kind::Fluid) == fluid0);
  const double speed = mean_fluid_speed(P);
  INFO("mean speed " << speed << " m/s, limit " << 0.01 * std::sqrt(g * H));
  CHECK(speed < 0.01 * std::sqrt(g * H));
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != mps::Kind::Fluid) continue;
    const auto x = P.x.col(Eigen::Index(i));
    CHECK((x[0] > 0 && x[0] < W && x[1] > 0 && x[1] < 1.2 * H));
  }
  const double p_bed = p_sum / double(p_n);
  INFO("time-averaged bed pressure " << p_bed << " Pa vs rho g H = " << rho * g * H << " Pa");
  CHECK(std::abs(p_bed - rho * g * H) < 0.05 * rho * g * H);
}

namespace {
struct KoshizukaModel : mps::model<2> {
  using kernel = mps::kernels::Koshizuka<double>;
};
struct LinearEosNoTurbulence : mps::model<2> {
  using eos = mps::eos::Linear<double>;
  using turbulence = mps::turbulence::None;
};
}  // namespace

TEMPLATE_TEST_CASE("composition: swapped components compile and run a short dam break", "[solver][composition]",
                   mps::model<2>, KoshizukaModel, LinearEosNoTurbulence, mps::delta_wc_mps_model<2>) {
  const auto d = column(0.1, 0.2, 0.4);
  const double l0 = 0.01;
  auto sim = make<TestType>(d, l0, params_for<TestType>(d, l0));
  const auto fluid0 = sim.particles().count(mps::Kind::Fluid);
  const double front0 = mps::probes::surge_front(sim.particles(), l0);
  sim.run_until(0.1);
  CHECK(sim.particles().count(mps::Kind::Fluid) == fluid0);
  CHECK(sim.steps() > 10);
  // The column collapses: the front has moved downstream.
  CHECK(mps::probes::surge_front(sim.particles(), l0) > front0 + 2 * l0);
}

TEST_CASE("parameters are validated once with messages naming them", "[solver][validation]") {
  const auto d = column(0.1, 0.1, 0.2);
  const double l0 = 0.01;
  auto expect = [&](auto change, const std::string& words) {
    Params p = params_for(d, l0);
    change(p);
    CHECK_THROWS_WITH(make(d, l0, p), Catch::Contains(words));
  };
  expect([](Params& p) { p.spacing = -0.01; }, "spacing (l0) [m] = -0.01 is outside the allowed range (0, inf)");
  expect([](Params& p) { p.spacing = 0; }, "spacing (l0)");
  expect([](Params& p) { p.re_over_l0 = 1.0; }, "re/l0 = 1 is outside the allowed range (1, inf)");
  expect([](Params& p) { p.free_surface.beta = 0; }, "beta) = 0 is outside the allowed range (0, 1]");
  expect([](Params& p) { p.free_surface.beta = 1.2; }, "beta) = 1.2");
  expect([](Params& p) { p.integrator.courant = 0; }, "Courant number (C) = 0 is outside the allowed range (0, 1]");
  expect([](Params& p) { p.integrator.courant = 1.5; }, "Courant number (C) = 1.5");
  expect([](Params& p) { p.eos.sound_speed = -1; }, "sound speed (c0) [m/s] = -1");
  CHECK_THROWS_WITH(mps::Solver<mps::model<2>>(mps::Particles<2>{}, params_for(d, l0)),
                    Catch::Contains("fluid set is empty"));
  // c0 below 10 u_max is allowed but warned, naming both numbers.
  Params slow = params_for(d, l0);
  slow.eos.sound_speed = 5;
  auto sim = make(d, l0, slow);
  REQUIRE(sim.warnings().size() == 1);
  CHECK_THAT(sim.warnings()[0], Catch::Contains("c0 = 5 m/s") && Catch::Contains("1.40071") &&
                                    Catch::Contains("14.0071 m/s"));
}

TEST_CASE("run-time stops name the step, the time and the particle id", "[solver][validation]") {
  const auto d = column(0.1, 0.1, 0.2);
  const double l0 = 0.01;
  SECTION("a particle leaving the domain") {
    Params p = params_for(d, l0);
    p.domain_lo = mps::Vec<2>(-0.05, -0.05);
    p.domain_hi = mps::Vec<2>(0.25, 0.125);  // lid just above the water
    auto parts = d.build(l0, three_dummies);
    parts.u.col(95) = mps::Vec<2>(0, 3.0);  // a surface particle thrown upwards
    mps::Solver<mps::model<2>> sim(std::move(parts), p);
    CHECK_THROWS_WITH(sim.run_until(0.2), Catch::Contains("left the domain") && Catch::Contains("particle id 95") &&
                                              Catch::Contains("step "));
  }
  SECTION("fluid going over the top of a wall, and fluid inside one") {
    Params p = params_for(d, l0);
    auto parts = d.prepare(p);  // the fluid region and the walls' top (0.12 m) as built
    REQUIRE(p.wall_top == Approx(0.12));
    p.domain_lo = mps::Vec<2>(-0.5, -0.5);
    p.domain_hi = mps::Vec<2>(0.7, 0.5);
    const auto i = std::size_t(std::find(parts.kind.begin(), parts.kind.end(), mps::Kind::Fluid) - parts.kind.begin());
    const auto id = std::to_string(parts.id[i]);
    auto over = parts, inside = parts;
    over.x.col(Eigen::Index(i)) = mps::Vec<2>(0.23, 0.15);  // beyond the right wall, above its top
    inside.x.col(Eigen::Index(i)) = mps::Vec<2>(0.23, 0.05);  // in the right wall's layers
    // Placed over a wall's top, fluid is a mistake of the case, refused also
    // where the run would take spray out (remove_spilled).
    for (const bool remove : {false, true}) {
      INFO("remove_spilled = " << remove);
      auto q = p;
      q.remove_spilled = remove;
      CHECK_THROWS_AS((mps::Solver<mps::model<2>>(over, q)), mps::InvalidArgument);
      CHECK_THROWS_WITH((mps::Solver<mps::model<2>>(over, q)),
                        Catch::Contains("fluid particle id " + id + " starts over the top of a wall") &&
                            Catch::Contains("walls' top at 0.12 m"));
    }
    CHECK_THROWS_WITH((mps::Solver<mps::model<2>>(std::move(inside), p)),
                      Catch::Contains("inside or behind a wall layer at step 0") && Catch::Contains("particle id " + id));
  }
  SECTION("a non-finite value") {
    auto parts = d.build(l0, three_dummies);
    parts.u(0, 7) = std::numeric_limits<double>::quiet_NaN();
    // Found when the solver is built, before any step.
    CHECK_THROWS_WITH((mps::Solver<mps::model<2>>(std::move(parts), params_for(d, l0))),
                      Catch::Contains("non-finite value at step 0") && Catch::Contains("particle id 7"));
  }
  SECTION("a collapsing time step") {
    Params p = params_for(d, l0);
    p.domain_lo = mps::Vec<2>(-10, -10);
    p.domain_hi = mps::Vec<2>(10, 10);
    auto parts = d.build(l0, three_dummies);
    parts.u.col(3) = mps::Vec<2>(1e9, 0);  // 1e-6 x CFL needs |u| > 1e6 c0... far beyond
    mps::Solver<mps::model<2>> sim(std::move(parts), p);
    CHECK_THROWS_WITH(sim.step(), Catch::Contains("time step collapsed") && Catch::Contains("particle id 3"));
  }
}

TEST_CASE("fluid over a wall's top is taken out of the run, counted, and restarts bit-identically", "[solver][spill]") {
  // A 0.1 m column in a 0.2 m tank whose walls end at 0.12 m, and one drop
  // above the water by the right wall, thrown up and over it: 1 m/s towards
  // the wall, 0.5 m/s up. It crosses the wall's first layer (x = 0.205 m)
  // after about 15 ms, 1.6 l0 above the wall's top particle.
  const auto d = column(0.1, 0.1, 0.2);
  const double l0 = 0.01;
  Params p = params_for(d, l0);
  const auto built = d.prepare(p);
  REQUIRE(p.wall_top == Approx(0.12));
  p.domain_lo = mps::Vec<2>(-0.5, -0.5);
  p.domain_hi = mps::Vec<2>(0.7, 0.5);
  auto with_drop = [&] {
    auto parts = built;
    parts.add({mps::Vec<2>(0.19, 0.125)}, mps::Kind::Fluid);
    parts.u.col(Eigen::Index(parts.size() - 1)) = mps::Vec<2>(1.0, 0.5);
    return parts;
  };
  const std::int64_t drop = with_drop().id.back();
  const std::size_t fluid = with_drop().count(mps::Kind::Fluid);
  auto has = [](const mps::Particles<2>& P, std::int64_t id) {
    return std::find(P.id.begin(), P.id.end(), id) != P.id.end();
  };
  SECTION("without remove_spilled the run stops, saying how to go on") {
    mps::Solver<mps::model<2>> sim(with_drop(), p);
    CHECK_THROWS_WITH(sim.run_until(0.05), Catch::Contains("went over the top of a wall") &&
                                               Catch::Contains("particle id " + std::to_string(drop)) &&
                                               Catch::Contains("--remove-spilled"));
  }
  SECTION("with it the drop leaves the run, counted, and the rest runs on") {
    const auto dir = std::filesystem::temp_directory_path() / "mps_test_spill";
    std::filesystem::create_directories(dir);
    p.remove_spilled = true;
    mps::Solver<mps::model<2>> a(with_drop(), p);
    a.run_until(0.005);
    REQUIRE(a.spilled() == 0);
    a.save_checkpoint(dir / "before.mpsc");
    a.run_until(0.03);
    REQUIRE(a.spilled() == 1);
    CHECK(!has(a.particles(), drop));
    CHECK(a.particles().count(mps::Kind::Fluid) == fluid - 1);
    CHECK(a.initial_fluid_count() == fluid);
    // It left when it crossed the wall's first layer, above the top: 10 to 20 ms.
    CHECK(a.first_spill_time() > 0.01);
    CHECK(a.first_spill_time() < 0.02);
    // Every other particle is still there, once, and the list covers them.
    std::set<std::int64_t> ids(a.particles().id.begin(), a.particles().id.end());
    CHECK(ids.size() == with_drop().size() - 1);
    CHECK(a.state().neighbors.list().size() == a.particles().size());
    a.save_checkpoint(dir / "after.mpsc");
    a.run_until(0.04);

    // Restarts, from before the spill (which then happens again) and from
    // after it (a state of fewer particles), reach the same state.
    for (const char* file : {"before.mpsc", "after.mpsc"}) {
      INFO(file);
      mps::Solver<mps::model<2>> b(with_drop(), p);
      b.restore(dir / file);
      b.run_until(0.04);
      CHECK(b.spilled() == 1);
      CHECK(b.first_spill_time() == a.first_spill_time());
      CHECK(b.steps() == a.steps());
      REQUIRE(b.particles().size() == a.particles().size());
      CHECK(b.particles().id == a.particles().id);
      CHECK((b.particles().x.array() == a.particles().x.array()).all());
      CHECK((b.particles().p.array() == a.particles().p.array()).all());
    }
    // A restart may switch the removal off: the state so far is the same.
    auto off = p;
    off.remove_spilled = false;
    mps::Solver<mps::model<2>> c(with_drop(), off);
    c.restore(dir / "after.mpsc");
    CHECK(c.spilled() == 1);
    // A case of other particles is refused, naming the spilled ones.
    auto longer = column(0.1, 0.1, 0.25);
    Params q = params_for(longer, l0);
    auto parts = longer.prepare(q);
    q.domain_lo = p.domain_lo;
    q.domain_hi = p.domain_hi;
    q.eos.sound_speed = p.eos.sound_speed;
    q.expected_max_speed = p.expected_max_speed;
    mps::Solver<mps::model<2>> e(std::move(parts), q);
    CHECK_THROWS_WITH(e.restore(dir / "after.mpsc"), Catch::Contains("(and 1 spilled over a wall's top)"));
    std::filesystem::remove_all(dir);
  }
}

TEST_CASE("reordering by cell applies one permutation to every field", "[solver][particles]") {
  mps::Particles<2> P;
  P.add({mps::Vec<2>(0, 0), mps::Vec<2>(1, 0), mps::Vec<2>(2, 0)}, mps::Kind::Fluid);
  P.add({mps::Vec<2>(3, 0)}, mps::Kind::Wall, 1);
  for (Eigen::Index i = 0; i < 4; ++i) {
    P.u.col(i) = mps::Vec<2>(10.0 * double(i), 0);
    P.p[i] = 100.0 * double(i);
  }
  P.permute({3, 1, 0, 2});
  CHECK(P.id == std::vector<std::int64_t>{3, 1, 0, 2});
  for (Eigen::Index i = 0; i < 4; ++i) {
    const auto id = double(P.id[std::size_t(i)]);
    CHECK(P.x(0, i) == id);
    CHECK(P.u(0, i) == 10 * id);
    CHECK(P.p[i] == 100 * id);
  }
  CHECK(P.kind[0] == mps::Kind::Wall);
  CHECK(P.motion[0] == 1);
  CHECK_THROWS_AS(P.permute({0, 1}), mps::InvalidArgument);

  // In a run that reorders often, ids stay a permutation of the originals.
  const auto d = column(0.1, 0.1, 0.2);
  Params p = params_for(d, 0.01);
  p.neighbors.reorder_every = 1;
  auto sim = make(d, 0.01, p);
  sim.run_until(0.02);
  CHECK(sim.state().neighbors.reorders() > 1);
  std::set<std::int64_t> ids(sim.particles().id.begin(), sim.particles().id.end());
  CHECK(ids.size() == sim.particles().size());
  CHECK(*ids.rbegin() == std::int64_t(sim.particles().size()) - 1);
}

TEST_CASE("a moving wall follows its prescribed velocity", "[solver][boundary]") {
  // A plate of wall particles at x = 0.2 m, lifted at 1.5 m/s from t = 0.
  const PlateCase c(0.2);
  const double l0 = c.l0;
  mps::boundary::MovingWall<2> gate{.velocity = mps::Vec<2>(0, 1.5), .start = 0, .stop = 0.05};
  mps::Solver<mps::model<2>> sim(c.particles(), c.p, {gate});
  sim.run_until(0.08);
  const auto& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.motion[i] == 1) {
      const double y0 = (double(P.id[i] - (std::int64_t(P.size()) - 5)) + 0.5) * l0;
      // moved for 0.05 s (to within one step), then stopped
      CHECK(P.x(1, Eigen::Index(i)) - y0 == Approx(1.5 * 0.05).margin(1.5 * sim.dt() * 1.01));
      CHECK(P.x(0, Eigen::Index(i)) == 0.2);
    }
  CHECK_THROWS_WITH(mps::Solver<mps::model<2>>(c.particles(), c.p), Catch::Contains("follows moving wall 1"));
}

TEST_CASE("wall + dummy particles: every solid particle's n and p are the formulas' as the water and a gate move",
          "[solver][boundary]") {
  // The solid particles far from the water and from anything moving are
  // computed once per neighbour list and then left as they are; checked here
  // against the formulas summed over all particles, after steps on which the
  // list was not new, while the column spreads over the bed and a gate
  // plate (wall particles) rises through the water.
  const PlateCase c(0.12);
  auto p = c.p;
  p.neighbors.reorder_every = 1;  // the particles renumbered at every list build too
  mps::boundary::MovingWall<2> gate{.velocity = mps::Vec<2>(0, 0.5), .start = 0, .stop = 0.2};
  mps::Solver<mps::model<2>> sim(c.particles(), p, {gate});
  auto& s = sim.state();
  int checks = 0;
  SolidCount counted;
  long last_builds = -1;
  while (sim.time() < 0.12) {
    sim.step();
    // The boundary once more at the step's end positions, on a list it has
    // already seen (and that still holds every pair within re).
    const bool list_was_new = s.neighbors.builds() != last_builds;
    last_builds = s.neighbors.builds();
    if (list_was_new || sim.steps() % 25 != 0 || s.neighbors.stale(s.particles.x)) continue;
    s.boundary.update_pressure(s);
    ++checks;
    const auto c_step = check_solid_formulas(s, sim.steps());
    counted.wet_walls += c_step.wet_walls;
    counted.loaded_dummies += c_step.loaded_dummies;
  }
  INFO(checks << " checks, " << counted.wet_walls << " wet walls, " << counted.loaded_dummies
                << " dummies with p > 0, summed over them");
  CHECK(checks >= 3);
  CHECK(s.neighbors.reorders() > 3);
  CHECK(counted.wet_walls > 100);
  CHECK(counted.loaded_dummies > 50);
}

TEST_CASE("wall + dummy particles: a boundary copied from another solver recomputes on this one's list",
          "[solver][boundary]") {
  // What the boundary derives from a neighbour list (the solid particles that
  // stay as they are, the dummies' walls) is kept with the list's version,
  // and no two lists written share one: a component copied from another
  // solver, whose list was built as often but whose particles are numbered
  // otherwise, does not take that solver's cache for this one's.
  const PlateCase c(0.12);
  auto pb = c.p;
  pb.neighbors.reorder_every = 1;
  mps::boundary::MovingWall<2> gate{.velocity = mps::Vec<2>(0, 0.5), .start = 0, .stop = 0.2};
  mps::Solver<mps::model<2>> a(c.particles(), c.p, {gate}), b(c.particles(), pb, {gate});
  auto& sb = b.state();
  while (a.time() < 0.06) a.step();
  while (sb.neighbors.builds() < a.state().neighbors.builds()) b.step();
  REQUIRE(sb.neighbors.builds() == a.state().neighbors.builds());
  REQUIRE(sb.neighbors.reorders() > a.state().neighbors.reorders());
  REQUIRE_FALSE(sb.neighbors.stale(sb.particles.x));
  sb.boundary = a.state().boundary;
  sb.boundary.update_pressure(sb);
  const auto counted = check_solid_formulas(sb, b.steps());
  CHECK(counted.wet_walls > 20);
  CHECK(counted.loaded_dummies > 10);
}

TEST_CASE("geometry: blocks and tanks on the lattice", "[geometry]") {
  const auto block = mps::geometry::fill_box<2, double>(mps::Vec<2>(0, 0), mps::Vec<2>(0.1, 0.2), 0.01);
  CHECK(block.size() == 200);
  CHECK(block.front().x() == Approx(0.005));
  CHECK_THROWS_WITH((mps::geometry::fill_box<2, double>(mps::Vec<2>(0, 0), mps::Vec<2>(0.105, 0.2), 0.01)),
                    Catch::Contains("not a positive whole number"));
  // Tank 0.1 x 0.1 inner, open top, 1 wall + 3 dummy layers.
  const auto t = mps::geometry::tank<2, double>(mps::Vec<2>(0, 0), mps::Vec<2>(0.1, 0.1), 0.01, 1, 3, true);
  // wall: bed row (10 + 2 corners) + two side columns of 10
  CHECK(t.wall.size() == 12 + 20);
  // all layers: (10 + 8) x (10 + 4) minus the 10 x 10 interior
  CHECK(t.wall.size() + t.dummy.size() == 18 * 14 - 100);
  using mps::boundary::WallAndDummy;
  CHECK(WallAndDummy::layers(2.1, 1.0).dummy == 3);
  CHECK(WallAndDummy::layers(3.1, 1.0).dummy == 3);
  CHECK(WallAndDummy::layers(4.0, 1.0).dummy == 3);
  CHECK(WallAndDummy::layers(4.5, 1.0).dummy == 4);
  CHECK(WallAndDummy::layers(4.5, 1.0).wall == 1);
  // A tank too small for its column is refused before anything is built.
  auto bad = column(0.3, 0.1, 0.2);
  CHECK_THROWS_WITH(bad.build(0.01, three_dummies), Catch::Contains("does not fit in the tank"));
}

TEST_CASE("parameters: one description lists every parameter once, with a unit and a range", "[solver][parameters]") {
  Params p;
  std::set<std::string> keys, flags;
  std::size_t fields = 0;
  p.for_each_part([&](std::string_view slot, std::string_view name, const auto& part) {
    CHECK(!name.empty());
    mps::for_each_field(part, [&](const mps::Spec& s, const auto&) {
      ++fields;
      CHECK(keys.insert(std::string(slot) + "." + std::string(s.key)).second);
      if (!s.flag.empty()) CHECK(flags.insert(std::string(s.flag)).second);
      CHECK(!s.unit.empty());
      CHECK(!s.label.empty());
    });
  });
  // case (4) + eos (2) + free surface (1) + turbulence (1) + pressure (1) + integrator (11) + neighbours (2)
  CHECK(fields == 22);
  CHECK(flags.count("dx") == 1);
  CHECK(flags.count("c0") == 1);
  CHECK(flags.count("keep-negative-pressure") == 1);
  // A component validates its own parameters, naming the slot.
  p = params_for(column(0.1, 0.1, 0.2), 0.01);
  p.neighbors.skin_over_l0 = 3;
  CHECK_THROWS_WITH(make(column(0.1, 0.1, 0.2), 0.01, p),
                    Catch::Contains("neighbour-list skin / l0 = 3 is outside the allowed range [0, 2] (neighbors)"));
  p = params_for(column(0.1, 0.1, 0.2), 0.01);
  p.eos.sound_speed = Params::unset;
  CHECK_THROWS_WITH(make(column(0.1, 0.1, 0.2), 0.01, p), Catch::Contains("sound speed (c0) [m/s] is not set"));
}

namespace {
struct WallsOnly : mps::boundary::WallAndDummy {
  using WallAndDummy::WallAndDummy;
  static constexpr std::array<mps::Kind, 1> kinds{mps::Kind::Wall};
};
struct NoDummies : mps::model<2> {
  using boundary = WallsOnly;
};
}  // namespace

TEST_CASE("the solver names its components and refuses kinds its boundary does not use", "[solver][composition]") {
  const auto names = mps::Solver<mps::model<2>>::components();
  REQUIRE(names.size() == 8);
  CHECK(names[0].first == "kernel");
  CHECK(names[5].first == "pressure");
  CHECK(names[5].second == mps::pressure::WcMps::name);
  CHECK(names[3].second == mps::free_surface::BetaTest<>::name);

  const auto d = column(0.1, 0.1, 0.2);
  CHECK_THROWS_WITH(make<NoDummies>(d, 0.01, params_for<NoDummies>(d, 0.01)),
                    Catch::Contains("is a dummy particle, which the boundary") && Catch::Contains("does not use"));
}

TEST_CASE("checkpoints restore bit-identically and refuse other parameters, naming the key", "[solver][checkpoint]") {
  const auto d = column(0.1, 0.1, 0.2);
  const double l0 = 0.01;
  const auto dir = std::filesystem::temp_directory_path() / "mps_test_checkpoint";
  std::filesystem::create_directories(dir);
  auto a = make(d, l0, params_for(d, l0));
  a.run_until(0.02);
  const double wall_at_save = a.total_wall_seconds();
  CHECK(wall_at_save == a.wall_seconds());
  a.save_checkpoint(dir / "a.mpsc");
  a.run_until(0.04);
  auto b = make(d, l0, params_for(d, l0));
  b.restore(dir / "a.mpsc");
  CHECK(b.time() == Approx(0.02).margin(a.dt()));
  const long resumed_at = b.steps();
  b.run_until(0.04);
  CHECK(b.steps() == a.steps());
  // Its throughput counts the steps it ran, not the checkpoint's.
  CHECK(b.steps_run() == a.steps() - resumed_at);
  CHECK(b.particle_steps_per_second() ==
        Approx(double(b.particles().size()) * double(b.steps_run()) / b.wall_seconds()));
  // Its wall time from t = 0 adds the checkpoint's to its own.
  CHECK(wall_at_save > 0);
  CHECK(b.total_wall_seconds() == Approx(wall_at_save + b.wall_seconds()));
  CHECK((b.particles().x.array() == a.particles().x.array()).all());
  CHECK((b.particles().p.array() == a.particles().p.array()).all());

  // A run restored from a checkpoint of step 0 does not report t = 0 again
  // (the original run did): its observers start at the next interval.
  auto z = make(d, l0, params_for(d, l0));
  z.save_checkpoint(dir / "zero.mpsc");
  auto y = make(d, l0, params_for(d, l0));
  y.restore(dir / "zero.mpsc");
  std::vector<double> reported;
  y.every(0.01, [&](const auto& s) { reported.push_back(double(s.time())); });
  y.run_until(0.02);
  REQUIRE(reported.size() == 2);
  CHECK(reported[0] >= 0.01);

  auto other = params_for(d, l0);
  other.free_surface.beta = 0.95;
  auto c = make(d, l0, other);
  CHECK_THROWS_WITH(c.restore(dir / "a.mpsc"), Catch::Contains("free_surface.beta = 0.97, this run has free_surface.beta = 0.95"));
  auto e = make<LinearEosNoTurbulence>(d, l0, params_for<LinearEosNoTurbulence>(d, l0));
  CHECK_THROWS_WITH(e.restore(dir / "a.mpsc"), Catch::Contains("was written with eos 'Tait'"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("collision guard: approaching pairs closer than 0.6 l0 rebound with the restitution", "[solver][collision]") {
  // Koshizuka et al. (1998): the approaching part of the relative normal
  // velocity is removed and (1 + e) of it reversed, shared equally between two
  // fluid particles; a solid neighbour takes no share. No forces otherwise
  // (no gravity, no viscosity, isolated particles are free-surface, p = 0), so
  // after one step the normal velocities are exactly the rebound ones and the
  // tangential ones are untouched.
  const double l0 = 0.01, e = 0.2;
  mps::Particles<2> P;
  P.add({mps::Vec<2>(0.5, 0.5), mps::Vec<2>(0.5 + 0.5 * l0, 0.5)}, mps::Kind::Fluid);  // head-on pair
  P.add({mps::Vec<2>(0.2, 0.5)}, mps::Kind::Fluid);                                   // towards the wall particle
  P.add({mps::Vec<2>(0.8, 0.5), mps::Vec<2>(0.8 + 0.7 * l0, 0.5)}, mps::Kind::Fluid);  // beyond 0.6 l0
  P.add({mps::Vec<2>(0.2, 0.5 - 0.5 * l0)}, mps::Kind::Wall);
  P.u.col(0) = mps::Vec<2>(1, 0);
  P.u.col(1) = mps::Vec<2>(-1, 0);
  P.u.col(2) = mps::Vec<2>(0.3, -1);
  P.u.col(3) = mps::Vec<2>(1, 0);
  P.u.col(4) = mps::Vec<2>(-1, 0);
  Params p;
  p.spacing = l0;
  p.gravity = mps::Vec<2>::Zero();
  p.integrator.viscosity = 0;
  p.integrator.artificial_viscosity = 0;
  p.integrator.restitution = e;
  p.turbulence.smagorinsky = 0;
  p.eos.sound_speed = 20;
  p.domain_lo = mps::Vec<2>(0, 0);
  p.domain_hi = mps::Vec<2>(1, 1);
  mps::Solver<mps::model<2>> sim(std::move(P), p);
  sim.step();
  const auto& Q = sim.particles();
  auto u = [&](std::int64_t id) -> mps::Vec<2> {
    for (std::size_t i = 0; i < Q.size(); ++i)
      if (Q.id[i] == id) return Q.u.col(Eigen::Index(i));
    FAIL("no particle id " << id);
    return {};
  };
  CHECK(u(0).x() == Approx(-e).margin(1e-12));
  CHECK(u(1).x() == Approx(e).margin(1e-12));
  CHECK(u(0).y() == 0);
  // Towards the wall particle: the normal is the line between them at the
  // moved position (the tangential speed has tilted it slightly).
  const mps::Vec<2> uc(0.3, -1), r = mps::Vec<2>(0.2, 0.5 - 0.5 * l0) - (mps::Vec<2>(0.2, 0.5) + sim.dt() * uc);
  const mps::Vec<2> expect_c = uc + (1 + e) * ((-uc).dot(r) / r.squaredNorm()) * r;
  CHECK((u(2) - expect_c).norm() <= 1e-12);
  CHECK(r.normalized().dot(u(2)) == Approx(-e * r.normalized().dot(uc)).epsilon(1e-12));  // rebound
  CHECK(u(2).x() > 0.3);
  CHECK(u(5).isZero());  // the wall particle is not moved
  // 0.7 l0 apart, approaching: left alone this step.
  CHECK(u(3).x() == Approx(1).margin(1e-12));
  CHECK(u(4).x() == Approx(-1).margin(1e-12));
}

// The particle shifting by its formula, brute force over every pair of the
// solver's state (Lind et al. 2012, eq. 11): dr_i = -A l0^2 (d/n0) sum_j
// r_ij w_ij / r_ij^2 over every particle the number density counts, for
// n_i >= threshold n0; with `tangential`, less its component along the
// direction towards the fluid neighbours the beta-test flags on that same
// recount. Per fluid particle id: its position, its shift, whether it was
// shifted (interior) and whether it has such neighbours (near the surface).
struct ShiftByFormula {
  mps::Vec<2> x, dr, normal;
  bool interior = false, near_surface = false;
};
template <class St>
std::map<std::int64_t, ShiftByFormula> shifts_by_formula(const St& s, double A, double threshold, bool tangential) {
  const auto& P = s.particles;
  const double re = s.kernel.radius(), n0 = s.reference.n0, l0 = s.params.spacing;
  const auto counted = [&](std::size_t i) {
    double count = 0;
    for (std::size_t j = 0; j < P.size(); ++j) {
      const double dist = (P.x.col(Eigen::Index(j)) - P.x.col(Eigen::Index(i))).norm();
      if (j != i && dist < re) count += s.kernel(dist);
    }
    return count;
  };
  std::vector<double> count(P.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == mps::Kind::Fluid) count[i] = counted(i);
  std::map<std::int64_t, ShiftByFormula> out;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != mps::Kind::Fluid) continue;
    ShiftByFormula f;
    f.x = P.x.col(Eigen::Index(i));
    mps::Vec<2> toward = mps::Vec<2>::Zero(), to_surface = mps::Vec<2>::Zero();
    for (std::size_t j = 0; j < P.size(); ++j) {
      const mps::Vec<2> r = P.x.col(Eigen::Index(j)) - f.x;
      const double dist = r.norm();
      if (j == i || dist >= re) continue;
      toward += s.kernel(dist) / (dist * dist) * r;
      if (P.kind[j] == mps::Kind::Fluid && s.free_surface.is_surface(count[j], n0)) to_surface += s.kernel(dist) * r;
    }
    f.interior = count[i] >= threshold * n0;
    f.near_surface = to_surface.norm() > 0;
    f.normal = f.near_surface ? mps::Vec<2>(to_surface.normalized()) : mps::Vec<2>::Zero();
    if (f.interior) f.dr = -A * l0 * l0 * 2 / n0 * toward;
    else f.dr.setZero();
    if (tangential) f.dr -= f.dr.dot(f.normal) * f.normal;
    out[P.id[i]] = f;
  }
  return out;
}

// The largest distance of a fluid particle of `P` from where `expect` puts it.
template <class Ps>
double worst_departure(const Ps& P, const std::map<std::int64_t, ShiftByFormula>& expect) {
  double worst = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != mps::Kind::Fluid) continue;
    const auto& f = expect.at(P.id[i]);
    worst = std::max(worst, (mps::Vec<2>(P.x.col(Eigen::Index(i))) - (f.x + f.dr)).norm());
  }
  return worst;
}

TEST_CASE("particle shifting: interior particles move by -A l0^2 <grad C>, away from crowding; the surface stays",
          "[solver][shifting]") {
  // From rest without gravity the prediction moves nothing but the shift, and
  // the pressure of the disturbed arrangement moves a particle by about
  // dt^2 |grad p| / rho, 1e-8 l0 at C = 1e-3: the step is the shift alone.
  const double l0 = 0.01, A = 0.1;
  const auto d = column(0.1, 0.1, 0.1);  // water across the whole tank
  auto p = params_for(d, l0);
  p.gravity = mps::Vec<2>::Zero();
  p.integrator.courant = 1e-3;
  p.integrator.shifting = A;
  auto parts = d.build(l0, mps::model<2>::boundary::layers(p.re_over_l0 * l0, l0));
  std::size_t pushed = 0;  // the interior particle nearest (0.05, 0.05), moved 0.1 l0 towards +x
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts.kind[i] == mps::Kind::Fluid &&
        (parts.x.col(Eigen::Index(i)) - mps::Vec<2>(0.05, 0.05)).norm() <
            (parts.x.col(Eigen::Index(pushed)) - mps::Vec<2>(0.05, 0.05)).norm())
      pushed = i;
  parts.x(0, Eigen::Index(pushed)) += 0.1 * l0;
  const std::int64_t pushed_id = parts.id[pushed];
  const mps::Vec<2> right = parts.x.col(Eigen::Index(pushed)) + mps::Vec<2>(0.9 * l0, 0);  // its crowded neighbour
  mps::Solver<mps::model<2>> sim(std::move(parts), p);

  const auto expect = shifts_by_formula(sim.state(), A, p.integrator.shifting_threshold, false);
  std::int64_t right_id = -1;
  int shifted = 0, surface = 0;
  double largest = 0;
  for (const auto& [id, f] : expect) {
    if ((f.x - right).norm() < 1e-9) right_id = id;
    shifted += f.interior && f.dr.norm() > 1e-4 * l0;
    surface += !f.interior;
    largest = std::max(largest, f.dr.norm());
  }
  REQUIRE(right_id >= 0);
  INFO(shifted << " particles shifted by more than 1e-4 l0, " << surface << " surface particles; largest shift "
               << largest / l0 << " l0");
  REQUIRE(shifted >= 8);
  REQUIRE(surface >= 10);

  sim.step();
  const auto& P = sim.particles();
  double surface_moved = 0;
  mps::Vec<2> moved_pushed = mps::Vec<2>::Zero(), moved_right = mps::Vec<2>::Zero();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != mps::Kind::Fluid) continue;
    const auto id = P.id[i];
    const auto& f = expect.at(id);
    const mps::Vec<2> x = P.x.col(Eigen::Index(i));
    if (!f.interior) surface_moved = std::max(surface_moved, (x - f.x).norm());
    if (id == pushed_id) moved_pushed = x - f.x;
    if (id == right_id) moved_right = x - f.x;
  }
  const double worst = worst_departure(P, expect);
  INFO("worst departure from the formula " << worst / l0 << " l0; a surface particle moved " << surface_moved / l0
                                           << " l0");
  CHECK(worst <= 1e-4 * largest);
  CHECK(surface_moved <= 1e-4 * largest);
  // The pushed particle goes back towards its site, the one it crowds away from it.
  CHECK(moved_pushed.x() < -0.1 * largest);
  CHECK(moved_right.x() > 0.1 * largest);
}

TEST_CASE("particle shifting, tangential near the surface: no shift towards the flagged particles, the full shift "
          "elsewhere",
          "[solver][shifting]") {
  // A column whose fluid is disturbed everywhere (every particle moved by up
  // to 0.05 l0 along each axis, a fixed pseudo-random pattern), so that every interior
  // particle has a concentration gradient. With shifting_tangential the
  // particles within re of a beta-flagged fluid particle move only along the
  // surface: their displacement towards the flagged ones is zero, while the
  // rest move by the full formula. Same single-step setting as the test above.
  const double l0 = 0.01, A = 0.1;
  const auto d = column(0.1, 0.1, 0.1);
  auto p = params_for(d, l0);
  p.gravity = mps::Vec<2>::Zero();
  p.integrator.courant = 1e-3;
  p.integrator.shifting = A;
  p.integrator.shifting_tangential = true;
  auto parts = d.build(l0, mps::model<2>::boundary::layers(p.re_over_l0 * l0, l0));
  std::uint32_t seed = 12345;
  const auto next = [&] {  // uniform in [-1, 1): a 32-bit linear congruential generator
    seed = 1664525u * seed + 1013904223u;
    return double(seed) / 2147483648.0 - 1;
  };
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts.kind[i] == mps::Kind::Fluid)
      for (int a = 0; a < 2; ++a) parts.x(a, Eigen::Index(i)) += 0.05 * l0 * next();
  mps::Solver<mps::model<2>> sim(std::move(parts), p);

  const auto full = shifts_by_formula(sim.state(), A, p.integrator.shifting_threshold, false);
  const auto expect = shifts_by_formula(sim.state(), A, p.integrator.shifting_threshold, true);
  int band = 0, deep = 0;
  double largest = 0, towards_before = 0, along_band = 0;
  for (const auto& [id, f] : expect) {
    largest = std::max(largest, full.at(id).dr.norm());
    if (!f.interior) continue;
    if (f.near_surface) {
      ++band;
      towards_before = std::max(towards_before, std::abs(full.at(id).dr.dot(f.normal)));
      along_band = std::max(along_band, f.dr.norm());
    } else
      ++deep;
  }
  INFO(band << " shifted particles near the surface, " << deep << " deeper; the largest full shift towards the "
            "surface " << towards_before / l0 << " l0, the largest tangential one " << along_band / l0 << " l0");
  REQUIRE(band >= 10);
  REQUIRE(deep >= 10);
  REQUIRE(towards_before > 0.1 * largest);  // the test can fail: there is a normal part to remove
  REQUIRE(along_band > 0.1 * largest);      // and a tangential part to keep

  sim.step();
  const auto& P = sim.particles();
  double towards_after = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != mps::Kind::Fluid) continue;
    const auto& f = expect.at(P.id[i]);
    if (f.near_surface) towards_after = std::max(towards_after, std::abs((P.x.col(Eigen::Index(i)) - f.x).dot(f.normal)));
  }
  const double worst = worst_departure(P, expect);
  INFO("worst departure from the formula " << worst / l0 << " l0; largest move towards the surface "
                                           << towards_after / l0 << " l0");
  CHECK(worst <= 1e-4 * largest);
  CHECK(towards_after <= 1e-4 * largest);
}

TEST_CASE("single precision: model<2, float> runs a dam break and follows double's", "[solver][float]") {
  // The same collapse (0.2 m x 0.2 m column, l0 = 0.01 m, 0.2 s) in float and
  // in double. float's rounding (1e-7 relative) is far below the particle
  // noise, so the surge fronts agree to within one particle spacing (measured:
  // 1.3e-4 m) and the fluid's mean height, the potential energy released, to
  // 0.5 % (measured: 4e-5).
  auto run = [](auto zero) {
    using S = decltype(zero);
    using M = mps::model<2, S>;
    const mps::geometry::DamBreak<S> d{.tank_length = S(0.6), .tank_height = S(0.3), .column_length = S(0.2),
                                       .column_height = S(0.2)};
    mps::Parameters<M> p;
    p.spacing = S(0.01);
    auto particles = d.prepare(p);  // fills in c0 first
    mps::Solver<M> sim(std::move(particles), p);
    sim.run_until(S(0.2));
    const auto& P = sim.particles();
    double height = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == mps::Kind::Fluid) height += double(P.x(1, Eigen::Index(i))), ++n;
    return std::pair{double(mps::probes::surge_front(P, S(0.01))), height / double(n)};
  };
  const auto [front_d, height_d] = run(0.0);
  const auto [front_f, height_f] = run(0.0f);
  INFO("front double " << front_d << " m, float " << front_f << " m; mean height " << height_d << " / " << height_f);
  CHECK(front_d > 0.35);  // the surge has run well out (0.2 m at the start)
  CHECK(std::abs(front_f - front_d) <= 0.01);
  CHECK(std::abs(height_f - height_d) <= 0.005 * height_d);
}

TEST_CASE("progress line: throughput and ETA of the last minute, not of the whole run", "[io][progress]") {
  // A run slows to 1 step/s for two minutes, then makes 4 steps/s for two more
  // (dt = 1 ms, 10^6 particles, to t = 10 s). The line after the fast spell
  // must read the fast rate (4 M particle-steps/s, ETA 9.4 s / 4 ms per s =
  // 2350 s), not the lifetime mean (2.5 M, ETA 3760 s).
  using clock = mps::io::Progress::clock;
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  const clock::time_point t0{};
  mps::io::Progress progress(10.0, 0.0, 0, 1.0, f, 60.0, t0);
  long step = 0;
  for (int k = 1; k <= 240; ++k) {
    step += k <= 120 ? 1 : 4;
    progress.update_at(t0 + std::chrono::seconds(k), 1e-3 * double(step), step, 1e-3, 1000000);
  }
  // Half a second later: within the one-second interval, so no line.
  progress.update_at(t0 + std::chrono::milliseconds(240500), 1e-3 * double(step + 2), step + 2, 1e-3, 1000000);
  std::rewind(f);
  std::vector<std::string> lines;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) lines.emplace_back(buf);
  std::fclose(f);
  REQUIRE(lines.size() == 240);
  INFO(lines[9] << lines[239]);
  // Before a full window the span is the run so far.
  CHECK(lines[9].find("1.00 M particle-steps/s over the last 10 s  ETA 9990 s") != std::string::npos);
  CHECK(lines[239].find("t = 0.6000 / 10.0000 s  step 600 ") != std::string::npos);
  CHECK(lines[239].find("4.00 M particle-steps/s over the last 60 s  ETA 2350 s") != std::string::npos);
}
