// A user's own components, composed with the library's, through find_package(mps)
// only: a kernel, an equation of state and a boundary written here, one line
// each in a model, and a short dam break. Exits non-zero if the run is wrong.
#include <cmath>
#include <cstdio>
#include <string_view>

#include <mps/mps.hpp>

// A quadratic weight, w = (1 - r/re)^2: the contract of mps::kernels::Kernel.
struct Quadratic {
  using scalar = double;
  static constexpr std::string_view name = "quadratic (1 - r/re)^2";
  explicit Quadratic(double re) : re_(re) {}
  [[nodiscard]] double radius() const { return re_; }
  [[nodiscard]] double operator()(double r) const { return r < re_ ? (1 - r / re_) * (1 - r / re_) : 0.0; }
  double re_;
};

// Tait with gamma = 1 written out (the linear law), own parameters struct.
struct Isothermal {
  using scalar = double;
  static constexpr std::string_view name = "isothermal";
  using parameters = mps::eos::FluidParameters<double>;
  explicit Isothermal(const parameters& p) : rho0(p.density), c0(p.sound_speed) {}
  [[nodiscard]] double pressure(double ratio) const { return rho0 * c0 * c0 * (ratio - 1); }
  [[nodiscard]] double ratio(double p) const { return 1 + p / (rho0 * c0 * c0); }
  [[nodiscard]] double sound_speed() const { return c0; }
  [[nodiscard]] double density() const { return rho0; }
  double rho0, c0;
};

// Walls and dummies where each dummy copies the pressure of its nearest wall
// particle (instead of the mean of those within re), with a setting of its own.
struct NearestWallPressure {
  static constexpr std::string_view name = "wall + dummy, nearest-wall dummy pressure";
  static constexpr std::array<mps::Kind, 2> kinds{mps::Kind::Wall, mps::Kind::Dummy};
  struct parameters {
    double wall_pressure_floor = 0;  // [Pa]
    template <class V>
    void describe(V& v) {
      v(mps::Spec{.key = "wall_pressure_floor_Pa", .flag = "wall-floor", .label = "wall pressure floor", .unit = "Pa",
                  .lo = 0},
        wall_pressure_floor);
    }
  };
  explicit NearestWallPressure(const parameters& p) : floor(p.wall_pressure_floor) {}

  template <class S>
  static mps::boundary::Layers layers(S re, S l0) {
    return {.wall = 1, .dummy = std::max(3, int(std::ceil(re / l0 - 1e-9)) - 1)};
  }
  static constexpr bool takes_part(mps::boundary::Use use, mps::Kind k) {
    return use != mps::boundary::Use::artificial_viscosity || k == mps::Kind::Fluid;
  }
  static constexpr double collision_share(mps::Kind k) { return k == mps::Kind::Fluid ? 0.5 : 1.0; }
  template <class St>
  void prescribe_motion(St&) const {}  // no moving walls in this boundary
  template <class St>
  void advance(St&, typename St::S) const {}

  template <class St>
  void update_pressure(St& s) const {
    auto& P = s.particles;
    const auto c = s.context();
    const double n0 = s.reference.n0;
    const auto is = [&](mps::Kind k) { return [&, k](std::size_t j) { return P.kind[j] == k; }; };
    mps::operators::for_each_target(P.size(), is(mps::Kind::Wall), [&](std::size_t i) {
      mps::operators::NumberDensitySum<double> n;
      c.for_each_pair(i, mps::operators::All{}, n);
      P.n[long(i)] = n.sum;
      P.p[long(i)] = s.free_surface.is_surface(n.sum, n0) ? 0.0 : std::max(floor, s.eos.pressure(n.sum / n0));
    });
    mps::operators::for_each_target(P.size(), is(mps::Kind::Dummy), [&](std::size_t i) {
      double best = INFINITY, p = 0;
      c.for_each_within(i, c.w.radius(), is(mps::Kind::Wall), [&](mps::Index j, const auto&, double r2) {
        if (r2 < best) best = r2, p = P.p[j];
      });
      P.p[long(i)] = p;
    });
  }
  double floor;
};

struct MyModel : mps::model<2> {
  using kernel = Quadratic;
  using eos = Isothermal;
  using boundary = NearestWallPressure;
};

int main() {
  const mps::geometry::DamBreak<double> dam{
      .tank_length = 0.4, .tank_height = 0.25, .column_length = 0.1, .column_height = 0.2};
  mps::Parameters<MyModel> prm;
  prm.spacing = 0.01;
  auto particles = dam.prepare(prm);
  mps::Solver<MyModel> sim(std::move(particles), prm);
  const double front0 = mps::probes::surge_front(sim.particles(), prm.spacing);
  const auto fluid0 = sim.particles().count(mps::Kind::Fluid);
  sim.run_until(0.1);
  const double front = mps::probes::surge_front(sim.particles(), prm.spacing);
  double dummy_p = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().kind[i] == mps::Kind::Dummy) dummy_p = std::max(dummy_p, sim.particles().p[long(i)]);
  std::printf("custom components: %ld steps, front %.3f -> %.3f m, max dummy pressure %.0f Pa\n", sim.steps(), front0,
              front, dummy_p);
  const bool ok = sim.particles().count(mps::Kind::Fluid) == fluid0 && front > front0 + 0.02 && dummy_p > 0 &&
                  MyModel::boundary::layers(0.031, 0.01).dummy == 3;
  return ok ? 0 : 1;
}
