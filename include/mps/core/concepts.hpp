#pragma once
// The contracts that components must meet to be composed into a solver. Each
// is a C++20 concept so that a wrong composition fails with the concept's name
// in the compiler message instead of deep inside a template.

#include <concepts>

namespace mps {

/// A radial MPS weight function: stateless apart from its parameters, with
///  - `scalar`      the floating-point type,
///  - `radius()`    the effective radius re [m]; W(r) = 0 for r >= re,
///  - `w(r)`        the weight at distance r [m], w >= 0, non-increasing in r.
template <class K>
concept Kernel = requires(const K& k, typename K::scalar r) {
  typename K::scalar;
  requires std::floating_point<typename K::scalar>;
  { k.radius() } -> std::same_as<typename K::scalar>;
  { k(r) } -> std::same_as<typename K::scalar>;
  requires std::constructible_from<K, typename K::scalar>;
};

/// An equation of state mapping the number-density ratio n/n0 to pressure [Pa]
/// and back:
///  - `pressure(ratio)`  p(n/n0), with p(1) = 0,
///  - `ratio(p)`         the inverse,
///  - `sound_speed()`    the (artificial) speed of sound c0 [m/s],
///  - `density()`        the reference density rho0 [kg/m^3],
///  - constructible from (rho0, c0).
template <class E>
concept EquationOfState = requires(const E& e, typename E::scalar x) {
  typename E::scalar;
  { e.pressure(x) } -> std::same_as<typename E::scalar>;
  { e.ratio(x) } -> std::same_as<typename E::scalar>;
  { e.sound_speed() } -> std::same_as<typename E::scalar>;
  { e.density() } -> std::same_as<typename E::scalar>;
  requires std::constructible_from<E, typename E::scalar, typename E::scalar>;
};

}  // namespace mps
