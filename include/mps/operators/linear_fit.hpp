#pragma once
// Kernel-weighted linear fit of a scalar field about a point x (moving least
// squares with a linear basis; Belytschko et al. 1996, Comput. Methods Appl.
// Mech. Engrg. 139:3):
//   minimise sum_j w_j (phi_j - a - b.(x_j - x))^2,   phi(x) = a, grad phi(x) = b,
// exact for a linear field on any arrangement of at least D + 1 points that
// is not degenerate, also where the support is one-sided (on a wall, at a
// free surface). The basis is (1, r / re), so the moment matrix is
// dimensionless; a fit whose normalised moment matrix has a pivot below
// 1e-4 (the points near a line, or a plane in 3D) is ill-posed and solve()
// says so. Used by the pressure sensors (probes::interpolated_pressure) and
// by the free-surface pressure of pressure::DeltaWcMps.

#include <Eigen/Dense>

#include <cmath>
#include <optional>

#include "mps/core/vec.hpp"

namespace mps::operators {

template <int D, std::floating_point S>
struct LinearFitSum {
  using Matrix = Eigen::Matrix<S, D + 1, D + 1>;
  using Vector = Eigen::Matrix<S, D + 1, 1>;

  /// The fitted value at the point and the gradient [phi / m].
  struct Result {
    S value;
    Vec<D, S> gradient;
  };

  S re;  ///< the kernel radius [m]: the basis' length scale
  Matrix moments = Matrix::Zero();
  Vector rhs = Vector::Zero();
  S sum_w = 0;
  int count = 0;

  /// One point at r = x_j - x with weight w > 0 and value phi_j.
  void add(const Vec<D, S>& r, S w, S phi) {
    Vector basis;
    basis[0] = 1;
    basis.template tail<D>() = r / re;
    moments.noalias() += w * basis * basis.transpose();
    rhs += (w * phi) * basis;
    sum_w += w;
    ++count;
  }

  /// The fit, or nothing where it is ill-posed (fewer than D + 1 points, a
  /// near-singular moment matrix, a non-finite result).
  [[nodiscard]] std::optional<Result> solve() const {
    if (count <= D || !(sum_w > S(0))) return std::nullopt;
    const Eigen::LDLT<Matrix> ldlt(moments / sum_w);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > S(1e-4))) return std::nullopt;
    const Vector c = ldlt.solve(rhs / sum_w);
    if (!c.allFinite()) return std::nullopt;
    return Result{c[0], c.template tail<D>() / re};
  }
};

}  // namespace mps::operators
