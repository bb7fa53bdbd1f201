#pragma once
// Compressed-row (CSR) list of neighbours: the neighbours of particle i are
// index[offset[i] .. offset[i+1]). Every search in this folder produces one; the
// operators consume it. A full list: each pair appears once from each side.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mps/core/vec.hpp"

namespace mps::neighbors {

/// A version that no list written in this program has had before (1, 2, ...;
/// one counter per program or Python module, which holds its own copy).
inline std::uint64_t next_version() noexcept {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

struct NeighborList {
  std::vector<Index> offset;  ///< size() + 1 entries
  std::vector<Index> index;   ///< neighbour indices, grouped by particle
  /// Set by every search each time it writes the list, to next_version()
  /// (0: never written), so that what is derived from a list can tell whether
  /// it still holds. No two writes of any lists share a version, so a cache
  /// carried to another list (a component copied between solvers, a list
  /// replaced by a new one) is never taken for that list's.
  std::uint64_t version = 0;

  [[nodiscard]] std::size_t size() const noexcept { return offset.empty() ? 0 : offset.size() - 1; }
  [[nodiscard]] std::size_t pairs() const noexcept { return index.size(); }
  [[nodiscard]] std::span<const Index> operator[](std::size_t i) const noexcept {
    return {index.data() + offset[i], index.data() + offset[i + 1]};
  }
};

}  // namespace mps::neighbors
