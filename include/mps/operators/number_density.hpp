#pragma once
// Particle number density, SPEC eq. (3): n_i = sum_{j != i} W(|r_j - r_i|, re).

#include "mps/operators/common.hpp"

namespace mps::operators {

template <int D, std::floating_point S, Kernel K, ParticleFilter F = All>
void number_density(const VecField<D, S>& x, const NeighborList& nl, const K& w, ScalarField<S>& n,
                    const F& active = {}) {
  const auto np = static_cast<std::ptrdiff_t>(nl.size());
  n.resize(np);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < np; ++i) {
    S sum = 0;
    if (active(static_cast<std::size_t>(i))) {
      const Vec<D, S> xi = x.col(i);
      for (const Index j : nl[static_cast<std::size_t>(i)])
        if (active(j)) sum += w((x.col(j) - xi).norm());
    }
    n[i] = sum;
  }
}

}  // namespace mps::operators
