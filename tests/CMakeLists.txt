find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(mps_tests
  main.cpp
  test_kernels.cpp
  test_eos.cpp
  test_neighbors.cpp
  test_operators.cpp)
target_link_libraries(mps_tests PRIVATE mps::mps Catch2::Catch2)
mps_project_target(mps_tests)
catch_discover_tests(mps_tests PROPERTIES LABELS unit)

# A downstream project, built twice: against the installed tree with
# find_package(mps) and through add_subdirectory.
set(_ds ${CMAKE_CURRENT_BINARY_DIR}/downstream)
add_test(NAME downstream_find_package
  COMMAND ${CMAKE_COMMAND} -DMODE=find_package -DMPS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DMPS_BINARY_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${_ds}/find_package
          -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
add_test(NAME downstream_add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DMODE=add_subdirectory -DMPS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DMPS_BINARY_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${_ds}/add_subdirectory
          -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
set_tests_properties(downstream_find_package downstream_add_subdirectory PROPERTIES LABELS package)
