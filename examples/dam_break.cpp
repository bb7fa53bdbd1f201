// A dam break in a rectangular tank, described entirely by flags: your own tank,
// column, downstream water, gate, gauges and pressure sensors.
//
//   dam_break --tank-length 3.22 --tank-height 1 --column-length 1.2 --column-height 0.6
//             --gauge 2.725 --gauge 2.228 --pressure-sensor 0.16 --dx 0.015 --end-time 2
//
// probes.csv: t_s, front_m, gauge1_m, gauge2_m, ..., pressure1_Pa, ... in the order given.

#include "common/dam_break_case.hpp"

int main(int argc, char** argv) {
  CLI::App cli("mps dam_break: a dam break in a rectangular tank, from flags ");
  app::Setup setup(0.01, {.out = "out/dam_break", .end_time = 1.0});
  app::DamBreakCase c;
  c.dam = {.tank_length = 2.0, .tank_height = 0.6, .column_length = 0.5, .column_height = 0.4};
  setup.add_flags(cli);
  add_dam_break_flags(cli, c);
  return mps::harness::main(cli, argc, argv, [&] { return setup.with_scheme([&](auto& prm) { return app::run_dam_break("dam_break", c, prm, setup.o); }); });
}
