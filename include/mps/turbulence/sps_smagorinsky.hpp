#pragma once
// Sub-particle-scale turbulence, Smagorinsky closure (Gotoh et al. 2001;
// Jafari Nodoushan et al. 2015, eq. 12-13):
//   nu_t,i = (Cs Delta)^2 sqrt(2 S:S),   S = (grad u + grad u^T)/2,
// with Delta = l0 and grad u the MPS gradient of each velocity component
// (operators::TensorGradientSum; no minimum substitution). The paper gives no
// Cs; 0.12 is in the range 0.1-0.2 used in the literature.

#include <cmath>
#include <string_view>

#include "mps/core/parameter.hpp"
#include "mps/operators/gradient.hpp"

namespace mps::turbulence {

struct SpsSmagorinsky {
  static constexpr std::string_view name = "SPS Smagorinsky (Gotoh et al. 2001)";
  static constexpr bool enabled = true;

  struct parameters {
    double smagorinsky = 0.12;  ///< Cs [-], in [0, 1]
    template <class V>
    void describe(V& v) {
      v(Spec{.key = "smagorinsky_cs", .flag = "cs", .label = "Smagorinsky constant (Cs)", .lo = 0, .hi = 1},
        smagorinsky);
    }
  };

  SpsSmagorinsky() : SpsSmagorinsky(parameters{}) {}
  explicit SpsSmagorinsky(const parameters& p) : cs(p.smagorinsky) { validate_fields(p, name); }

  /// Eddy viscosity [m^2/s] of every target (0 for the others); the velocity
  /// gradient takes the neighbours `take` admits (walls carry their own velocity).
  template <class Ctx, operators::ParticleFilter T, operators::ParticleFilter F>
  void eddy_viscosity(const Ctx& c, const VecField<Ctx::dimension, typename Ctx::scalar>& u, typename Ctx::scalar l0,
                      const T& targets, const F& take, ScalarField<typename Ctx::scalar>& nu_t) const {
    constexpr int D = Ctx::dimension;
    using S = typename Ctx::scalar;
    nu_t.setZero(static_cast<Eigen::Index>(c.size()));
    const S scale = operators::gradient_scale<D>(c.n0);
    const S cl = S(cs) * l0;
    const S c2 = cl * cl;
    operators::for_each_target(c.size(), targets, [&](std::size_t i) {
      operators::TensorGradientSum<D, S> g(u, i);
      c.for_each_pair(i, take, g);
      const Eigen::Matrix<S, D, D> grad = g.sum * scale;
      const Eigen::Matrix<S, D, D> strain = S(0.5) * (grad + grad.transpose());
      nu_t[static_cast<Eigen::Index>(i)] = c2 * std::sqrt(S(2) * strain.squaredNorm());
    });
  }

  double cs;
};

}  // namespace mps::turbulence
