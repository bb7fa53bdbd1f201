#pragma once
// All pairs closer than a radius by checking every pair: O(N^2). The test
// oracle for the cell list; too slow for production use.

#include <limits>

#include "mps/core/error.hpp"
#include "mps/neighbors/neighbor_list.hpp"

namespace mps::neighbors {

/// Fills `out` with, for each particle i, every j != i with |x_j - x_i| < radius,
/// in increasing j.
template <int D, std::floating_point S>
void brute_force(const VecField<D, S>& x, S radius, NeighborList& out) {
  const auto n = static_cast<std::size_t>(x.cols());
  if (n > std::numeric_limits<Index>::max()) throw InvalidArgument("brute_force: too many particles for 32-bit indices");
  const S r2 = radius * radius;
  std::vector<std::vector<Index>> lists(n);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    const Vec<D, S> xi = x.col(i);
    for (std::size_t j = 0; j < n; ++j)
      if (static_cast<std::size_t>(i) != j && (x.col(static_cast<Eigen::Index>(j)) - xi).squaredNorm() < r2)
        lists[static_cast<std::size_t>(i)].push_back(static_cast<Index>(j));
  }
  out.offset.assign(n + 1, 0);
  out.index.clear();
  for (std::size_t i = 0; i < n; ++i) {
    out.index.insert(out.index.end(), lists[i].begin(), lists[i].end());
    out.offset[i + 1] = static_cast<Index>(out.index.size());
  }
}

}  // namespace mps::neighbors
