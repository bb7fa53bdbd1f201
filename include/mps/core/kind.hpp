#pragma once
#include <cstdint>
#include <string_view>

namespace mps {

/// Role of a particle (Koshizuka et al. 1995 wall + dummy boundary).
///  - Fluid: moves with the flow.
///  - Wall:  first solid layer; takes part in number density and gets a
///           pressure from the equation of state (clamped at zero).
///  - Dummy: outer solid layers; only complete the kernel support of wall and
///           near-wall fluid particles, carry no pressure of their own.
enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2 };

inline constexpr std::string_view to_string(Kind k) {
  switch (k) {
    case Kind::Fluid: return "fluid";
    case Kind::Wall: return "wall";
    case Kind::Dummy: return "dummy";
  }
  return "unknown";
}

}  // namespace mps
