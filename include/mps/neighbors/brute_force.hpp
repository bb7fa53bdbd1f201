#pragma once
// All pairs closer than a radius by checking every pair: O(N^2). The test
// oracle for the cell list; too slow for production use.

#include <algorithm>
#include <limits>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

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
  // Each pair is tested once (j > i) and recorded for both sides.
  std::vector<std::vector<std::pair<Index, Index>>> found;
#pragma omp parallel
  {
#pragma omp single
    {
      int threads = 1;
#ifdef _OPENMP
      threads = omp_get_num_threads();
#endif
      found.resize(static_cast<std::size_t>(threads));
    }
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    auto& mine = found[static_cast<std::size_t>(t)];
    const S* p = x.data();
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
      const S* xi = p + D * i;
      for (std::size_t j = static_cast<std::size_t>(i) + 1; j < n; ++j) {
        const S* xj = p + D * j;
        S d2 = 0;
        for (int d = 0; d < D; ++d) d2 += (xj[d] - xi[d]) * (xj[d] - xi[d]);
        if (d2 < r2) mine.emplace_back(static_cast<Index>(i), static_cast<Index>(j));
      }
    }
  }
  std::vector<std::vector<Index>> lists(n);
  for (const auto& f : found)
    for (auto [i, j] : f) {
      lists[i].push_back(j);
      lists[j].push_back(i);
    }
  for (auto& l : lists) std::sort(l.begin(), l.end());
  out.version = next_version();
  out.offset.assign(n + 1, 0);
  out.index.clear();
  for (std::size_t i = 0; i < n; ++i) {
    out.index.insert(out.index.end(), lists[i].begin(), lists[i].end());
    out.offset[i + 1] = static_cast<Index>(out.index.size());
  }
}

}  // namespace mps::neighbors
