#pragma once
// The contracts that components must meet to be composed into a solver. Each
// is a C++20 concept so that a wrong composition fails with the concept's name
// in the compiler message instead of deep inside a template.

#include <concepts>
#include <vector>

#include "mps/core/kind.hpp"
#include "mps/core/vec.hpp"
#include "mps/neighbors/neighbor_list.hpp"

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

/// A free-surface detector: `is_surface(n, n0)` for the number density after
/// the prediction step; constructible from its threshold.
template <class F, class S>
concept FreeSurfaceTest = std::constructible_from<F, S> && requires(const F& f, S n) {
  { f.is_surface(n, n) } -> std::convertible_to<bool>;
};

/// A turbulence closure: `enabled` says whether it adds an eddy viscosity;
/// constructible from its model constant (e.g. Cs).
template <class T>
concept TurbulenceModel = std::constructible_from<T, double> && requires {
  { T::enabled } -> std::convertible_to<bool>;
};

/// A solid-boundary treatment: which kinds carry pressure and enter the
/// pressure gradient, how wall pressure is limited, how many dummy layers.
template <class B>
concept BoundaryHandler = requires(Kind k, double p, double re) {
  { B::in_pressure_gradient(k) } -> std::convertible_to<bool>;
  { B::has_pressure(k) } -> std::convertible_to<bool>;
  { B::wall_pressure(p) } -> std::convertible_to<double>;
  { B::dummy_layers(re, re) } -> std::convertible_to<int>;
};

/// A fixed-radius neighbour search over a box: build(x), then a CSR list of
/// the pairs closer than a radius <= its cell size, and an order of the
/// particles that improves locality.
template <class N, int D, class S>
concept NeighborSearch = std::constructible_from<N, Vec<D, S>, Vec<D, S>, S> &&
    requires(N& n, const VecField<D, S>& x, S r, neighbors::NeighborList& out) {
      n.build(x);
      n.neighbor_list(x, r, out);
      { n.cell_order() } -> std::convertible_to<const std::vector<Index>&>;
    };

}  // namespace mps
