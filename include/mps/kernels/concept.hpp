#pragma once
// The contract of an MPS weight function (Koshizuka & Oka 1996).

#include <concepts>
#include <string_view>

namespace mps::kernels {

/// A radial MPS weight function, a small value type:
///  - `scalar`     the floating-point type,
///  - `name`       what run.json calls it (with the paper),
///  - `radius()`   the effective radius re [m]; w(r) = 0 for r >= re,
///  - `w(r)`       the weight at distance r [m], w >= 0, non-increasing in r,
///  - constructible from re [m].
template <class K>
concept Kernel = requires(const K& k, typename K::scalar r) {
  typename K::scalar;
  requires std::floating_point<typename K::scalar>;
  { K::name } -> std::convertible_to<std::string_view>;
  { k.radius() } -> std::same_as<typename K::scalar>;
  { k(r) } -> std::same_as<typename K::scalar>;
  requires std::constructible_from<K, typename K::scalar>;
};

/// A kernel that also gives its slope dw/dr(r) [1/m] for 0 < r < re (0 beyond),
/// so that the time derivative of a number density can be summed exactly
/// (pressure::DeltaWcMps).
template <class K>
concept DifferentiableKernel = Kernel<K> && requires(const K& k, typename K::scalar r) {
  { k.derivative(r) } -> std::same_as<typename K::scalar>;
};

}  // namespace mps::kernels
