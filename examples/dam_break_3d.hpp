#pragma once
// dam_break's 3D path, in its own translation unit (examples/dam_break_3d.cpp).

#include <string>
#include <vector>

#include "common/case.hpp"
#include "common/dam_break_case.hpp"

/// Runs the tank of the flags in 3D, `width` across y [m], with the boxes
/// "X0,X1,Y0,Y1,Z0,Z1" [m] of `obstacles` standing in it; refuses the 2D-only flags.
int run_dam_break_3d(CLI::App& cli, const app::Setup& setup, const app::DamBreakCase& c, double width,
                     const std::vector<std::string>& obstacles);
