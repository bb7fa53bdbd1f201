// Equations of state and the time-step rules (Jafari Nodoushan et al. 2015, eq. 20-21).
#include <catch2/catch.hpp>

#include <cmath>

#include "mps/eos/linear.hpp"
#include "mps/eos/sound_speed.hpp"
#include "mps/eos/tait.hpp"

TEMPLATE_TEST_CASE("equation of state: p(n0) = 0 and the inverse round-trips", "[eos]", mps::eos::Tait<>,
                   mps::eos::Linear<>) {
  static_assert(mps::eos::EquationOfState<TestType>);
  const TestType e(1000.0, 20.0);
  CHECK(e.density() == 1000.0);
  CHECK(e.sound_speed() == 20.0);
  CHECK(e.pressure(1.0) == 0.0);
  for (double ratio : {0.9, 0.99, 1.0, 1.001, 1.01, 1.05}) {
    CHECK(e.ratio(e.pressure(ratio)) == Approx(ratio).epsilon(1e-13));
    // monotone: higher number density, higher pressure
    CHECK(e.pressure(ratio * 1.001) > e.pressure(ratio));
  }
  // Sound speed: dp/drho at rho0 equals c0^2 for both forms.
  const double h = 1e-6;
  const double dpdrho = (e.pressure(1 + h) - e.pressure(1 - h)) / (2 * h * 1000.0);
  CHECK(dpdrho == Approx(400.0).epsilon(1e-8));
  CHECK_THROWS_AS(TestType(0.0, 10.0), mps::InvalidArgument);
  CHECK_THROWS_AS(TestType(1000.0, -1.0), mps::InvalidArgument);
}

TEST_CASE("Tait: gamma = 7 by default and the value of the paper's constant k", "[eos]") {
  const mps::eos::Tait<> e(1000.0, 30.0);
  STATIC_REQUIRE(mps::eos::Tait<>::gamma == 7);
  CHECK(e.stiffness() == Approx(1000.0 * 900.0 / 7.0));
  CHECK(e.pressure(1.01) == Approx(1000.0 * 900.0 / 7.0 * (std::pow(1.01, 7) - 1)).epsilon(1e-14));
}

TEST_CASE("sound speed and CFL step helpers", "[eos]") {
  CHECK(mps::eos::sound_speed(3.0) == 30.0);
  CHECK(mps::eos::sound_speed(3.0, 15.0) == 45.0);
  CHECK(mps::eos::cfl_time_step(0.2, 0.01, 40.0) == Approx(5e-5));
  CHECK_THROWS_AS(mps::eos::sound_speed(0.0), mps::InvalidArgument);
  CHECK_THROWS_AS(mps::eos::cfl_time_step(0.0, 0.01, 40.0), mps::InvalidArgument);
  CHECK_THROWS_AS(mps::eos::cfl_time_step(1.5, 0.01, 40.0), mps::InvalidArgument);
  CHECK_THROWS_AS(mps::eos::cfl_time_step(0.2, -0.01, 40.0), mps::InvalidArgument);
}
