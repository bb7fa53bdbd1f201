// The control of the compile-fail tests: the same kind of program with every
// slot complete compiles (so a failure above is the missing member, not the setup).
#include "mps/mps.hpp"

struct Model : mps::model<2> {
  using kernel = mps::kernels::Koshizuka<double>;
};

int main() {
  mps::Solver<Model>* sim = nullptr;
  return sim ? int(sim->steps()) : 0;
}
