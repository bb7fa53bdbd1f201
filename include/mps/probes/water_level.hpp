#pragma once
// Free-surface elevation in a vertical strip x0 <= x < x1 (a gauge, or the
// column at the upstream wall): the height of the topmost fluid particle in
// the strip that is connected to the bed through vertical gaps <= max_gap
// (default 2 l0), plus half a spacing (the particle's half cell), measured from
// `bed` (default y = 0). Spray above a gap is ignored. 0 when the strip is dry.

#include <vector>

#include "mps/core/particles.hpp"
#include "mps/probes/chain.hpp"

namespace mps::probes {

template <int D, std::floating_point S>
[[nodiscard]] S water_level(const Particles<D, S>& p, S x0, S x1, S l0, S bed = S(0), S max_gap_over_l0 = S(2)) {
  std::vector<S> ys;
  ys.push_back(bed - S(0.5) * l0);  // start the chain at the bed
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    if (p.kind[i] == Kind::Fluid && p.x(0, c) >= x0 && p.x(0, c) < x1) ys.push_back(p.x(D - 1, c));
  }
  if (ys.size() == 1) return S(0);
  const auto top = connected_max(ys, max_gap_over_l0 * l0);
  const S h = *top + S(0.5) * l0 - bed;
  return h > 0 ? h : S(0);
}

}  // namespace mps::probes
