#pragma once
// The one place the library version lives. CMake parses the three lines below
// (keep their form: `inline constexpr int version_<part> = <number>;`).

namespace mps {

inline constexpr int version_major = 0;
inline constexpr int version_minor = 1;
inline constexpr int version_patch = 0;

/// "major.minor.patch", for run records and --version output.
inline constexpr const char* version_string = "0.1.0";

}  // namespace mps
