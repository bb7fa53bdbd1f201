#pragma once
// MPS divergence (Koshizuka & Oka 1996), standard sign:
//   <div u>_i = d/n0 sum_j (u_j - u_i).r_ij / |r_ij|^2  w_ij

#include "mps/operators/gradient.hpp"

namespace mps::operators {

/// Pair term of the divergence at particle i: sum += (u_j - u_i).r_ij w_ij / r_ij^2.
template <int D, std::floating_point S>
struct DivergenceSum {
  const VecField<D, S>& u;
  Vec<D, S> u_i;
  S sum = 0;

  DivergenceSum(const VecField<D, S>& f, std::size_t i) : u(f), u_i(f.col(static_cast<Eigen::Index>(i))) {}
  template <class P>
  void operator()(const P& p) {
    sum += (u.col(p.j) - u_i).dot(p.r) * p.w / p.r2;
  }
};

/// <div u>_i of every target (0 for the others) over the neighbours `take` admits.
template <class Ctx, ParticleFilter T = All, ParticleFilter F = All>
void divergence(const Ctx& c, const VecField<Ctx::dimension, typename Ctx::scalar>& u, ScalarField<typename Ctx::scalar>& out,
                const T& targets = {}, const F& take = {}) {
  constexpr int D = Ctx::dimension;
  using S = typename Ctx::scalar;
  const S scale = gradient_scale<D>(c.n0);
  out.setZero(static_cast<Eigen::Index>(c.size()));
  for_each_target(c.size(), targets, [&](std::size_t i) {
    DivergenceSum<D, S> s(u, i);
    c.for_each_pair(i, take, s);
    out[static_cast<Eigen::Index>(i)] = scale * s.sum;
  });
}

}  // namespace mps::operators
