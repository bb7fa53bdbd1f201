#pragma once
// MPS Laplacian (Koshizuka & Oka 1996, eq. 10), standard sign:
//   <lap phi>_i = 2d/(lambda n0) sum_j (phi_j - phi_i) w_ij
// for a scalar field, and component-wise for a vector field (viscous diffusion).

#include "mps/operators/context.hpp"

namespace mps::operators {

/// Normalisation 2d / (lambda n0) of the Laplacian.
template <int D, std::floating_point S>
[[nodiscard]] constexpr S laplacian_scale(S n0, S lambda) noexcept {
  return S(2 * D) / (lambda * n0);
}

/// Pair term of the Laplacian at particle i: sum += (phi_j - phi_i) w_ij.
/// Field is a ScalarField or a VecField.
template <class Field>
struct LaplacianSum {
  using value_type = typename detail::element<Field>::type;
  const Field& phi;
  value_type phi_i;
  value_type sum = detail::element<Field>::zero();

  LaplacianSum(const Field& f, std::size_t i) : phi(f), phi_i(detail::value_at(f, i)) {}
  template <class P>
  void operator()(const P& p) {
    sum += (detail::value_at(phi, p.j) - phi_i) * p.w;
  }
};

/// <lap phi>_i of every target (0 for the others) over the neighbours `take` admits.
template <class Ctx, class Field, ParticleFilter T = All, ParticleFilter F = All>
void laplacian(const Ctx& c, const Field& phi, Field& out, const T& targets = {}, const F& take = {}) {
  constexpr int D = Ctx::dimension;
  using S = typename Ctx::scalar;
  const S scale = laplacian_scale<D>(c.n0, c.lambda);
  if constexpr (std::same_as<Field, ScalarField<S>>)
    out.setZero(static_cast<Eigen::Index>(c.size()));
  else
    out.setZero(D, static_cast<Eigen::Index>(c.size()));
  for_each_target(c.size(), targets, [&](std::size_t i) {
    LaplacianSum<Field> s(phi, i);
    c.for_each_pair(i, take, s);
    if constexpr (std::same_as<Field, ScalarField<S>>)
      out[static_cast<Eigen::Index>(i)] = scale * s.sum;
    else
      out.col(static_cast<Eigen::Index>(i)) = scale * s.sum;
  });
}

}  // namespace mps::operators
