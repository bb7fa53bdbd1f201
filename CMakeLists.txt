cmake_minimum_required(VERSION 3.21)

# The version lives in include/mps/version.hpp; read it from there.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/mps/version.hpp" _mps_version_lines
     REGEX "inline constexpr int version_(major|minor|patch) = [0-9]+;")
foreach(_line IN LISTS _mps_version_lines)
  if(_line MATCHES "version_(major|minor|patch) = ([0-9]+);")
    set(_mps_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  endif()
endforeach()

project(mps VERSION ${_mps_major}.${_mps_minor}.${_mps_patch}
        DESCRIPTION "Header-only weakly compressible Moving Particle Semi-implicit (WC-MPS) library"
        LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(MPS_BUILD_TESTS "Build the mps tests" ${PROJECT_IS_TOP_LEVEL})
option(MPS_BUILD_EXAMPLES "Build the mps examples" ${PROJECT_IS_TOP_LEVEL})
option(MPS_BUILD_BENCHMARKS "Build the mps benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(MPS_USE_OPENMP "Parallelise the particle loops with OpenMP" ON)
# The Python module: on at top level when pybind11 is found (Debian: pybind11-dev).
if(PROJECT_IS_TOP_LEVEL)
  if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's interpreter, whatever python3 is first on PATH
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
option(MPS_BUILD_PYTHON "Build the mps Python module (pybind11)" ${pybind11_FOUND})
set(MPS_SANITIZERS "" CACHE STRING "Sanitizers for the project's own targets, e.g. address;undefined")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(mps INTERFACE)
add_library(mps::mps ALIAS mps)
target_include_directories(mps INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mps INTERFACE cxx_std_20)
target_link_libraries(mps INTERFACE Eigen3::Eigen)

# GCC 12 reports OpenMP 4.5: ask for no minimum version, or the search fails
# and the build silently goes single-threaded.
set(MPS_OPENMP_FOUND OFF)
if(MPS_USE_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(mps INTERFACE OpenMP::OpenMP_CXX)
    set(MPS_OPENMP_FOUND ON)
  else()
    message(WARNING "mps: OpenMP not found; the particle loops will run on one thread")
  endif()
endif()
set_target_properties(mps PROPERTIES EXPORT_NAME mps)

# Warnings, -Werror and sanitizers for this project's own targets only.
function(mps_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(NOT MPS_OPENMP_FOUND)
    target_compile_options(${target} PRIVATE -Wno-unknown-pragmas)
  endif()
  if(MPS_SANITIZERS)
    string(REPLACE ";" "," _san "${MPS_SANITIZERS}")
    target_compile_options(${target} PRIVATE -fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${_san})
    # GCC 12 reports false maybe-uninitialized warnings inside libstdc++
    # (std::regex, pulled in by Catch2) when sanitizers instrument the code.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
endfunction()

# ---- install + package config ------------------------------------------------
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS mps EXPORT mpsTargets)
set(MPS_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/mps)
install(EXPORT mpsTargets NAMESPACE mps:: DESTINATION ${MPS_CMAKE_DIR})
configure_package_config_file(cmake/mpsConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mpsConfig.cmake
  INSTALL_DESTINATION ${MPS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mpsConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mpsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mpsConfigVersion.cmake
  DESTINATION ${MPS_CMAKE_DIR})

# ---- project targets ---------------------------------------------------------
if(MPS_BUILD_EXAMPLES OR MPS_BUILD_TESTS)
  find_package(CLI11 REQUIRED)
endif()
if(MPS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MPS_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    find_package(pybind11 CONFIG REQUIRED)
  endif()
  add_subdirectory(python)
endif()
if(MPS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MPS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
