foreach(example hydrostatic martin_moyce dam_break janosi_wet_bed larocque zhou kleefsman)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE mps::mps CLI11::CLI11)
  target_include_directories(${example} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  mps_project_target(${example})
endforeach()
# dam_break's 3D models in a translation unit of their own (half the compiler's memory each).
target_sources(dam_break PRIVATE dam_break_3d.cpp)

# The plain API, no CLI11: Solver, every, run_until with a swapped component.
add_executable(plain_api plain_api.cpp)
target_link_libraries(plain_api PRIVATE mps::mps)
mps_project_target(plain_api)
