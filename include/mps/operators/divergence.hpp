#pragma once
// MPS divergence, standard sign (SPEC sec. 2.4; the printed eq. 8 is sign-inverted):
//   <div u>_i = d/n0 sum_j (u_j - u_i).(r_j - r_i) / |r_j - r_i|^2  W_ij

#include "mps/operators/common.hpp"

namespace mps::operators {

template <int D, std::floating_point S, Kernel K, ParticleFilter F = All>
void divergence(const VecField<D, S>& x, const NeighborList& nl, const K& w, const VecField<D, S>& u, S n0,
                ScalarField<S>& out, const F& active = {}) {
  const auto np = static_cast<std::ptrdiff_t>(nl.size());
  out.resize(np);
  const S scale = S(D) / n0;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < np; ++i) {
    S div = 0;
    if (active(static_cast<std::size_t>(i))) {
      const Vec<D, S> xi = x.col(i);
      const Vec<D, S> ui = u.col(i);
      for (const Index j : nl[static_cast<std::size_t>(i)]) {
        if (!active(j)) continue;
        const Vec<D, S> rij = x.col(j) - xi;
        const S r2 = rij.squaredNorm();
        div += (u.col(j) - ui).dot(rij) * w(std::sqrt(r2)) / r2;
      }
    }
    out[i] = scale * div;
  }
}

}  // namespace mps::operators
