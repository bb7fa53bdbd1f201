#pragma once
// Shared step of the free-surface probes: the extent of the part of a set of
// coordinates that is connected to a starting value through gaps no larger
// than `max_gap`. Values beyond the first larger gap (droplets, spray) are
// rejected rather than counted as the front or the surface.

#include <algorithm>
#include <optional>
#include <vector>

namespace mps::probes {

/// Sorts v and returns the largest value reachable from the smallest one
/// through steps <= max_gap; nullopt if v is empty.
template <class S>
std::optional<S> connected_max(std::vector<S>& v, S max_gap) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  S top = v.front();
  for (std::size_t k = 1; k < v.size() && v[k] - top <= max_gap; ++k) top = v[k];
  return top;
}

}  // namespace mps::probes
