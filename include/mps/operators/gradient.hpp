#pragma once
// MPS gradient, standard sign (Koshizuka & Oka 1996; SPEC sec. 2.3, which
// flags the printed eq. 7 as sign-inverted):
//   <grad phi>_i = d/n0 sum_j (phi_j - phi_i) (r_j - r_i) / |r_j - r_i|^2  W_ij
// and the minimum-pressure variant (Koshizuka et al. 1998), where phi_i is
// replaced by phi_hat_i = min of phi over i and its neighbours within re, so
// that every pair term is repulsive for pressure.

#include <algorithm>

#include "mps/operators/common.hpp"

namespace mps::operators {

template <int D, std::floating_point S, Kernel K, ParticleFilter F = All>
void gradient(const VecField<D, S>& x, const NeighborList& nl, const K& w, const ScalarField<S>& phi, S n0,
              VecField<D, S>& out, const F& active = {}) {
  const auto np = static_cast<std::ptrdiff_t>(nl.size());
  out.resize(D, np);
  const S scale = S(D) / n0;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < np; ++i) {
    Vec<D, S> g = Vec<D, S>::Zero();
    if (active(static_cast<std::size_t>(i))) {
      const Vec<D, S> xi = x.col(i);
      for (const Index j : nl[static_cast<std::size_t>(i)]) {
        if (!active(j)) continue;
        const Vec<D, S> rij = x.col(j) - xi;
        const S r2 = rij.squaredNorm();
        g += ((phi[j] - phi[i]) * w(std::sqrt(r2)) / r2) * rij;
      }
    }
    out.col(i) = scale * g;
  }
}

/// Gradient with the minimum substitution phi_i -> min(phi_i, phi_j : r_ij < re).
template <int D, std::floating_point S, Kernel K, ParticleFilter F = All>
void gradient_min(const VecField<D, S>& x, const NeighborList& nl, const K& w, const ScalarField<S>& phi, S n0,
                  VecField<D, S>& out, const F& active = {}) {
  const auto np = static_cast<std::ptrdiff_t>(nl.size());
  out.resize(D, np);
  const S scale = S(D) / n0;
  const S re2 = w.radius() * w.radius();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < np; ++i) {
    Vec<D, S> g = Vec<D, S>::Zero();
    if (active(static_cast<std::size_t>(i))) {
      const Vec<D, S> xi = x.col(i);
      const auto list = nl[static_cast<std::size_t>(i)];
      S phi_hat = phi[i];
      for (const Index j : list)
        if (active(j) && (x.col(j) - xi).squaredNorm() < re2) phi_hat = std::min(phi_hat, phi[j]);
      for (const Index j : list) {
        if (!active(j)) continue;
        const Vec<D, S> rij = x.col(j) - xi;
        const S r2 = rij.squaredNorm();
        g += ((phi[j] - phi_hat) * w(std::sqrt(r2)) / r2) * rij;
      }
    }
    out.col(i) = scale * g;
  }
}

}  // namespace mps::operators
