#pragma once
// MPS gradient (Koshizuka & Oka 1996, eq. 7), standard sign:
//   <grad phi>_i = d/n0 sum_j (phi_j - phi_i) r_ij / |r_ij|^2  w_ij
// its minimum form (Koshizuka et al. 1998), where phi_i is replaced by
// phi_hat_i = min(phi_i, phi_j : r_ij < re) so that every pair term of the
// pressure gradient is repulsive, and the gradient of a vector field (the
// velocity-gradient tensor of the SPS model, Gotoh et al. 2001).

#include <algorithm>

#include "mps/operators/context.hpp"

namespace mps::operators {

/// Normalisation d / n0 of the gradient and the divergence.
template <int D, std::floating_point S>
[[nodiscard]] constexpr S gradient_scale(S n0) noexcept {
  return S(D) / n0;
}

/// Pair term of the gradient of a scalar field about the value `phi_i` (the
/// particle's own value, or phi_hat for the minimum form):
/// sum += (phi_j - phi_i) w_ij / r_ij^2 r_ij.
template <int D, std::floating_point S>
struct GradientSum {
  const ScalarField<S>& phi;
  S phi_i;
  Vec<D, S> sum = Vec<D, S>::Zero();

  template <class P>
  void operator()(const P& p) {
    sum += ((phi[p.j] - phi_i) * p.w / p.r2) * p.r;
  }
};

/// Pair term of the minimum-form gradient (Koshizuka et al. 1998) in one
/// pass: phi_hat_i is not known before the last neighbour, so the pass sums
/// about phi_i and the sum of the weights, and sum() shifts the reference:
///   sum_j (phi_j - phi_hat) w r / r^2 = sum_j (phi_j - phi_i) w r / r^2 - (phi_hat - phi_i) sum_j w r / r^2.
/// The same value as GradientSum about phi_hat up to rounding, without the
/// extra pass over the neighbours that finds phi_hat first.
template <int D, std::floating_point S>
struct MinimumGradientSum {
  const ScalarField<S>& phi;
  S phi_i, phi_hat;
  Vec<D, S> about_i = Vec<D, S>::Zero();
  Vec<D, S> weights = Vec<D, S>::Zero();

  MinimumGradientSum(const ScalarField<S>& f, std::size_t i)
      : phi(f), phi_i(f[static_cast<Eigen::Index>(i)]), phi_hat(phi_i) {}
  template <class P>
  void operator()(const P& p) {
    const S pj = phi[p.j];
    const Vec<D, S> wr = (p.w / p.r2) * p.r;
    about_i += (pj - phi_i) * wr;
    weights += wr;
    phi_hat = std::min(phi_hat, pj);
  }
  [[nodiscard]] Vec<D, S> sum() const { return about_i - (phi_hat - phi_i) * weights; }
};

/// Pair term of the gradient of a vector field u at particle i, a D x D tensor
/// (row a: grad u_a): sum += (w_ij / r_ij^2) (u_j - u_i) r_ij^T.
template <int D, std::floating_point S>
struct TensorGradientSum {
  const VecField<D, S>& u;
  Vec<D, S> u_i;
  Eigen::Matrix<S, D, D> sum = Eigen::Matrix<S, D, D>::Zero();

  TensorGradientSum(const VecField<D, S>& f, std::size_t i) : u(f), u_i(f.col(static_cast<Eigen::Index>(i))) {}
  template <class P>
  void operator()(const P& p) {
    sum.noalias() += (p.w / p.r2) * (u.col(p.j) - u_i) * p.r.transpose();
  }
};

/// Pair term of the moment matrix M_i = sum_j (w_ij / r_ij^2) r_ij r_ij^T. On
/// a full isotropic neighbourhood (d/n0) M_i = I; M_i^-1 applied to a
/// GradientSum makes the gradient exact for linear fields on any particle
/// arrangement (the corrective matrix of Randles & Libersky 1996, used for
/// MPS by Khayyer & Gotoh 2011, Appl. Ocean Res. 33:251).
template <int D, std::floating_point S>
struct MomentSum {
  Eigen::Matrix<S, D, D> sum = Eigen::Matrix<S, D, D>::Zero();
  template <class P>
  void operator()(const P& p) {
    sum.noalias() += (p.w / p.r2) * p.r * p.r.transpose();
  }
};

/// <grad phi>_i of every target (zero for the others) over the neighbours `take` admits.
template <class Ctx, ParticleFilter T = All, ParticleFilter F = All>
void gradient(const Ctx& c, const ScalarField<typename Ctx::scalar>& phi, VecField<Ctx::dimension, typename Ctx::scalar>& out,
              const T& targets = {}, const F& take = {}) {
  constexpr int D = Ctx::dimension;
  using S = typename Ctx::scalar;
  const S scale = gradient_scale<D>(c.n0);
  out.setZero(D, static_cast<Eigen::Index>(c.size()));
  for_each_target(c.size(), targets, [&](std::size_t i) {
    GradientSum<D, S> g{phi, phi[static_cast<Eigen::Index>(i)]};
    c.for_each_pair(i, take, g);
    out.col(static_cast<Eigen::Index>(i)) = scale * g.sum;
  });
}

/// The minimum form: phi_i -> phi_hat_i (Koshizuka et al. 1998).
template <class Ctx, ParticleFilter T = All, ParticleFilter F = All>
void gradient_min(const Ctx& c, const ScalarField<typename Ctx::scalar>& phi,
                  VecField<Ctx::dimension, typename Ctx::scalar>& out, const T& targets = {}, const F& take = {}) {
  constexpr int D = Ctx::dimension;
  using S = typename Ctx::scalar;
  const S scale = gradient_scale<D>(c.n0);
  out.setZero(D, static_cast<Eigen::Index>(c.size()));
  for_each_target(c.size(), targets, [&](std::size_t i) {
    MinimumGradientSum<D, S> g(phi, i);
    c.for_each_pair(i, take, g);
    out.col(static_cast<Eigen::Index>(i)) = scale * g.sum();
  });
}

}  // namespace mps::operators
