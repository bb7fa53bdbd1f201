#pragma once
// MPS Laplacian, standard sign (Koshizuka & Oka 1996; SPEC eq. 9 with the sign
// corrected as SPEC sec. 2.5 notes):
//   <lap phi>_i = 2d/(lambda n0) sum_j (phi_j - phi_i) W_ij
// for a scalar field, and component-wise for a vector field.

#include "mps/operators/common.hpp"

namespace mps::operators {

template <int D, std::floating_point S, Kernel K, ParticleFilter F = All>
void laplacian(const VecField<D, S>& x, const NeighborList& nl, const K& w, const ScalarField<S>& phi, S n0, S lambda,
               ScalarField<S>& out, const F& active = {}) {
  const auto np = static_cast<std::ptrdiff_t>(nl.size());
  out.resize(np);
  const S scale = S(2 * D) / (lambda * n0);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < np; ++i) {
    S sum = 0;
    if (active(static_cast<std::size_t>(i))) {
      const Vec<D, S> xi = x.col(i);
      for (const Index j : nl[static_cast<std::size_t>(i)])
        if (active(j)) sum += (phi[j] - phi[i]) * w((x.col(j) - xi).norm());
    }
    out[i] = scale * sum;
  }
}

/// Vector Laplacian (each component separately), e.g. for viscous diffusion.
template <int D, std::floating_point S, Kernel K, ParticleFilter F = All>
void laplacian(const VecField<D, S>& x, const NeighborList& nl, const K& w, const VecField<D, S>& u, S n0, S lambda,
               VecField<D, S>& out, const F& active = {}) {
  const auto np = static_cast<std::ptrdiff_t>(nl.size());
  out.resize(D, np);
  const S scale = S(2 * D) / (lambda * n0);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < np; ++i) {
    Vec<D, S> sum = Vec<D, S>::Zero();
    if (active(static_cast<std::size_t>(i))) {
      const Vec<D, S> xi = x.col(i);
      const Vec<D, S> ui = u.col(i);
      for (const Index j : nl[static_cast<std::size_t>(i)])
        if (active(j)) sum += (u.col(j) - ui) * w((x.col(j) - xi).norm());
    }
    out.col(i) = scale * sum;
  }
}

}  // namespace mps::operators
