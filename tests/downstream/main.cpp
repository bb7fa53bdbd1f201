// Smallest useful use of mps from another project: kernel, lattice n0 and a
// neighbour search. Exits non-zero if the numbers are off.
#include <cmath>
#include <cstdio>

#include <mps/kernels/cubic.hpp>
#include <mps/kernels/reference.hpp>
#include <mps/neighbors/cell_list.hpp>
#include <mps/version.hpp>

int main() {
  const double l0 = 0.01;
  const mps::kernels::Cubic<double> w(2.1 * l0);
  const auto ref = mps::kernels::lattice_reference<2>(w, l0);
  mps::VecField<2> x(2, 25);
  for (int i = 0; i < 25; ++i) x.col(i) << (i % 5) * l0, (i / 5) * l0;
  mps::neighbors::CellList<2> cells(mps::Vec<2>::Zero(), mps::Vec<2>::Constant(0.05), w.radius());
  cells.build(x);
  mps::neighbors::NeighborList nl;
  cells.neighbor_list(x, w.radius(), nl);
  double n_centre = 0;
  for (auto j : nl[12]) n_centre += w((x.col(j) - x.col(12)).norm());
  std::printf("mps %s: n0 = %.6f, centre n = %.6f, pairs = %zu\n", mps::version_string, ref.n0, n_centre, nl.pairs());
  return std::abs(n_centre - ref.n0) < 1e-12 ? 0 : 1;
}
