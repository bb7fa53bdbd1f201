#pragma once
// Sub-particle-scale turbulence, Smagorinsky closure (Gotoh et al. 2001;
// Jafari Nodoushan et al. 2015, eq. 12-13):
//   nu_t,i = (Cs Delta)^2 sqrt(2 S:S),   S = (grad u + grad u^T)/2,
// with Delta = l0 and grad u the MPS gradient of each velocity component
// (operators::TensorGradientSum; no minimum substitution). The paper gives no
// Cs; 0.12 is in the range 0.1-0.2 used in the literature.

#include <cmath>
#include <concepts>
#include <cstddef>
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

  /// The pair term: the MPS gradient of the velocity, over the neighbours
  /// the boundary admits for it (walls carry their own velocity).
  template <int D, std::floating_point S>
  [[nodiscard]] operators::TensorGradientSum<D, S> pair_term(const VecField<D, S>& u, std::size_t i) const {
    return {u, i};
  }

  /// nu_t,i [m^2/s] from the summed velocity gradient.
  template <int D, std::floating_point S>
  [[nodiscard]] S eddy_viscosity(const operators::TensorGradientSum<D, S>& g, S n0, S l0) const {
    const Eigen::Matrix<S, D, D> grad = g.sum * operators::gradient_scale<D>(n0);
    const Eigen::Matrix<S, D, D> strain = S(0.5) * (grad + grad.transpose());
    const S cl = S(cs) * l0;
    return cl * cl * std::sqrt(S(2) * strain.squaredNorm());
  }

  double cs;
};

}  // namespace mps::turbulence
