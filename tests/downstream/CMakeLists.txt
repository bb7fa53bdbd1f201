# A user's project: consumes mps either as an installed package or as a subdirectory.
cmake_minimum_required(VERSION 3.21)
project(mps_downstream LANGUAGES CXX)

set(MPS_CONSUME "find_package" CACHE STRING "find_package or add_subdirectory")
if(MPS_CONSUME STREQUAL "find_package")
  find_package(mps 0.1 REQUIRED)
else()
  add_subdirectory(${MPS_SOURCE_DIR} mps)
  foreach(_t mps_tests martin_moyce hydrostatic)
    if(TARGET ${_t})
      message(FATAL_ERROR "mps leaked its own target ${_t} into a parent project")
    endif()
  endforeach()
endif()

add_executable(app main.cpp)
target_link_libraries(app PRIVATE mps::mps)
