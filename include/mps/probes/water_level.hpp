#pragma once
// Free-surface elevation above a horizontal patch (a gauge): the height of the
// topmost fluid particle whose horizontal coordinates lie in the patch and
// that is connected to the bed through vertical gaps <= max_gap (default
// 2 l0), plus half a spacing (the particle's half cell), measured from `bed`
// (default 0). Spray above a gap is ignored. 0 when the patch is dry.
//  - water_level(p, x0, x1, ...): the strip x0 <= x < x1 (2D; in 3D the strip
//    spans the whole width);
//  - water_level_in(p, lo, hi, ...): the patch lo <= (x[0..D-2]) < hi, e.g. a
//    square of edge 2 l0 around a 3D gauge's vertical line at (x, y).

#include <limits>
#include <vector>

#include "mps/core/particles.hpp"
#include "mps/probes/chain.hpp"

namespace mps::probes {

template <int D, std::floating_point S>
[[nodiscard]] S water_level_in(const Particles<D, S>& p, const Eigen::Matrix<S, D - 1, 1>& lo,
                               const Eigen::Matrix<S, D - 1, 1>& hi, S l0, S bed = S(0), S max_gap_over_l0 = S(2)) {
  std::vector<S> zs;
  zs.push_back(bed - S(0.5) * l0);  // start the chain at the bed
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const auto c = static_cast<Eigen::Index>(i);
    bool in = true;
    for (int d = 0; d + 1 < D; ++d) in = in && p.x(d, c) >= lo[d] && p.x(d, c) < hi[d];
    if (in) zs.push_back(p.x(D - 1, c));
  }
  if (zs.size() == 1) return S(0);
  const auto top = connected_max(zs, max_gap_over_l0 * l0);
  const S h = *top + S(0.5) * l0 - bed;
  return h > 0 ? h : S(0);
}

template <int D, std::floating_point S>
[[nodiscard]] S water_level(const Particles<D, S>& p, S x0, S x1, S l0, S bed = S(0), S max_gap_over_l0 = S(2)) {
  using H = Eigen::Matrix<S, D - 1, 1>;
  H lo = H::Constant(-std::numeric_limits<S>::infinity()), hi = H::Constant(std::numeric_limits<S>::infinity());
  lo[0] = x0;
  hi[0] = x1;
  return water_level_in(p, lo, hi, l0, bed, max_gap_over_l0);
}

}  // namespace mps::probes
