#pragma once
// The one default for the box particles must stay in (and the neighbour
// search covers): the particles' bounding box, widened to the lattice faces
// around the outermost centres (multiples of l0), with twice its height again
// above it for splashes and lifted gates.

#include <cmath>
#include <utility>

#include "mps/core/particles.hpp"

namespace mps::geometry {

template <int D, std::floating_point S>
[[nodiscard]] std::pair<Vec<D, S>, Vec<D, S>> default_domain(const Particles<D, S>& p, S l0) {
  Vec<D, S> lo = p.x.rowwise().minCoeff(), hi = p.x.rowwise().maxCoeff();
  for (int d = 0; d < D; ++d) {
    lo[d] = l0 * std::round((lo[d] - l0 / 2) / l0);
    hi[d] = l0 * std::round((hi[d] + l0 / 2) / l0);
  }
  hi[D - 1] += 2 * (hi[D - 1] - lo[D - 1]);
  return {lo, hi};
}

}  // namespace mps::geometry
