#pragma once
// Mean pressure of the particles of one kind inside a box: a pressure sensor
// on a wall (wall particles over the sensor's face) or a probe in the fluid.
// Returns 0 when the box holds no such particle.

#include "mps/core/particles.hpp"

namespace mps::probes {

template <int D, std::floating_point S>
[[nodiscard]] S mean_pressure(const Particles<D, S>& p, const Vec<D, S>& lo, const Vec<D, S>& hi, Kind kind) {
  S sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != kind) continue;
    const auto x = p.x.col(static_cast<Eigen::Index>(i));
    bool inside = true;
    for (int d = 0; d < D; ++d) inside = inside && x[d] >= lo[d] && x[d] <= hi[d];
    if (inside) {
      sum += p.p[static_cast<Eigen::Index>(i)];
      ++n;
    }
  }
  return n ? sum / S(n) : S(0);
}

}  // namespace mps::probes
