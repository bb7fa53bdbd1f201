#pragma once
// Particle number density (Koshizuka & Oka 1996, eq. 5):
//   n_i = sum_{j != i} w(|r_j - r_i|).

#include "mps/operators/context.hpp"

namespace mps::operators {

/// Pair term of the number density: sum += w_ij.
template <std::floating_point S>
struct NumberDensitySum {
  S sum = 0;
  template <class P>
  void operator()(const P& p) noexcept {
    sum += p.w;
  }
};

/// n_i of every target (0 for the others), over the neighbours `take` admits.
template <class Ctx, ParticleFilter T = All, ParticleFilter F = All>
void number_density(const Ctx& c, ScalarField<typename Ctx::scalar>& n, const T& targets = {}, const F& take = {}) {
  n.setZero(static_cast<Eigen::Index>(c.size()));
  for_each_target(c.size(), targets, [&](std::size_t i) {
    NumberDensitySum<typename Ctx::scalar> s;
    c.for_each_pair(i, take, s);
    n[static_cast<Eigen::Index>(i)] = s.sum;
  });
}

}  // namespace mps::operators
