#pragma once
// Sub-particle-scale turbulence, Smagorinsky closure (Gotoh et al. 2001;
// SPEC eq. 12-13):
//   nu_t,i = (Cs Delta)^2 sqrt(2 S:S),   S = (grad u + grad u^T)/2,
// with Delta = l0 and grad u from the standard-sign MPS gradient of each
// velocity component (no minimum substitution; SPEC sec. 3). The paper gives
// no Cs; 0.12 is in the range 0.1-0.2 used in the literature.

#include <cmath>
#include <sstream>
#include <string_view>

#include "mps/core/error.hpp"
#include "mps/operators/common.hpp"

namespace mps::turbulence {

struct SpsSmagorinsky {
  static constexpr std::string_view name = "SPS Smagorinsky (Gotoh et al. 2001)";
  static constexpr bool enabled = true;
  static constexpr double default_cs = 0.12;

  explicit SpsSmagorinsky(double cs_ = default_cs) : cs(cs_) {
    if (!(cs >= 0.0 && cs <= 1.0)) {
      std::ostringstream m;
      m << "turbulence: Smagorinsky constant Cs = " << cs << " is outside the allowed range [0, 1]";
      throw InvalidArgument(m.str());
    }
  }

  /// Eddy viscosity [m^2/s] of every active particle; the velocity gradient
  /// takes neighbours of every kind (walls carry their own velocity).
  template <int D, std::floating_point S, Kernel K, operators::ParticleFilter F>
  void eddy_viscosity(const VecField<D, S>& x, const neighbors::NeighborList& nl, const K& w, const VecField<D, S>& u,
                      S n0, S l0, ScalarField<S>& nu_t, const F& active) const {
    const auto np = static_cast<std::ptrdiff_t>(nl.size());
    nu_t.resize(np);
    const S scale = S(D) / n0;
    const S c = S(cs) * l0;
    const S c2 = c * c;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < np; ++i) {
      if (!active(static_cast<std::size_t>(i))) {
        nu_t[i] = 0;
        continue;
      }
      Eigen::Matrix<S, D, D> g = Eigen::Matrix<S, D, D>::Zero();
      const Vec<D, S> xi = x.col(i), ui = u.col(i);
      for (const Index j : nl[static_cast<std::size_t>(i)]) {
        const Vec<D, S> rij = x.col(j) - xi;
        const S r2 = rij.squaredNorm();
        const S wij = w(std::sqrt(r2));
        if (wij == S(0)) continue;
        g.noalias() += (wij / r2) * (u.col(j) - ui) * rij.transpose();
      }
      g *= scale;
      const Eigen::Matrix<S, D, D> strain = S(0.5) * (g + g.transpose());
      nu_t[i] = c2 * std::sqrt(S(2) * strain.squaredNorm());
    }
  }

  double cs;
};

}  // namespace mps::turbulence
