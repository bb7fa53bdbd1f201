#pragma once
// Particle storage as structure of arrays (one contiguous array per field),
// so a hot loop streams only the fields it reads.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "mps/core/error.hpp"
#include "mps/core/kind.hpp"
#include "mps/core/vec.hpp"

namespace mps {

template <int D, std::floating_point S = double>
  requires Dimension<D>
struct Particles {
  using Point = Vec<D, S>;

  VecField<D, S> x;                 ///< position [m]
  VecField<D, S> u;                 ///< velocity [m/s]
  ScalarField<S> p;                 ///< pressure [Pa]
  ScalarField<S> n;                 ///< particle number density [-]
  std::vector<Kind> kind;           ///< fluid / wall / dummy
  std::vector<std::uint8_t> motion; ///< 0: fixed; k > 0: follows moving wall k-1
  std::vector<std::int64_t> id;     ///< stable identity, survives reordering

  [[nodiscard]] std::size_t size() const noexcept { return kind.size(); }

  [[nodiscard]] std::size_t count(Kind k) const noexcept {
    return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
  }

  /// Appends particles at rest with zero pressure; ids continue from the largest so far.
  void add(const std::vector<Point>& points, Kind k, std::uint8_t motion_group = 0) {
    const auto old = static_cast<Eigen::Index>(size());
    const auto total = old + static_cast<Eigen::Index>(points.size());
    if (static_cast<std::size_t>(total) >= std::numeric_limits<Index>::max())
      throw InvalidArgument("Particles::add: more particles than 32-bit indices can address");
    x.conservativeResize(D, total);
    u.conservativeResize(D, total);
    p.conservativeResize(total);
    n.conservativeResize(total);
    std::int64_t next = id.empty() ? 0 : *std::max_element(id.begin(), id.end()) + 1;
    for (std::size_t k2 = 0; k2 < points.size(); ++k2) {
      const auto i = old + static_cast<Eigen::Index>(k2);
      x.col(i) = points[k2];
      u.col(i).setZero();
      p[i] = 0;
      n[i] = 0;
      kind.push_back(k);
      motion.push_back(motion_group);
      id.push_back(next++);
    }
  }

  /// Reorders every field by one permutation: new particle i = old particle order[i].
  void permute(const std::vector<Index>& order) {
    if (order.size() != size()) throw InvalidArgument("Particles::permute: permutation size differs from particle count");
    permute_columns(x, order);
    permute_columns(u, order);
    permute_rows(p, order);
    permute_rows(n, order);
    permute_vector(kind, order);
    permute_vector(motion, order);
    permute_vector(id, order);
  }

 private:
  template <class M>
  static void permute_columns(M& m, const std::vector<Index>& order) {
    M tmp(m.rows(), m.cols());
    for (std::size_t i = 0; i < order.size(); ++i) tmp.col(static_cast<Eigen::Index>(i)) = m.col(order[i]);
    m.swap(tmp);
  }
  template <class A>
  static void permute_rows(A& a, const std::vector<Index>& order) {
    A tmp(a.size());
    for (std::size_t i = 0; i < order.size(); ++i) tmp[static_cast<Eigen::Index>(i)] = a[order[i]];
    a.swap(tmp);
  }
  template <class T>
  static void permute_vector(std::vector<T>& v, const std::vector<Index>& order) {
    std::vector<T> tmp(v.size());
    for (std::size_t i = 0; i < order.size(); ++i) tmp[i] = v[order[i]];
    v.swap(tmp);
  }
};

}  // namespace mps
