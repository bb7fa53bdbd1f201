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

/// phi_hat_i = min(phi_i, phi_j) over the neighbours `take` admits within re.
template <class Ctx, ParticleFilter F>
[[nodiscard]] typename Ctx::scalar neighbourhood_min(const Ctx& c, std::size_t i, const ScalarField<typename Ctx::scalar>& phi,
                                                     const F& take) {
  auto m = phi[static_cast<Eigen::Index>(i)];
  c.for_each_within(i, c.w.radius(), take, [&](Index j, const auto&, auto) { m = std::min(m, phi[j]); });
  return m;
}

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
    GradientSum<D, S> g{phi, neighbourhood_min(c, i, phi, take)};
    c.for_each_pair(i, take, g);
    out.col(static_cast<Eigen::Index>(i)) = scale * g.sum;
  });
}

}  // namespace mps::operators
