# Driven by CTest: builds and runs the downstream project in MODE
# (find_package: install mps into a private prefix first; add_subdirectory).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(_args -S ${MPS_SOURCE_DIR}/tests/downstream -B ${WORK_DIR}/build -DCMAKE_CXX_COMPILER=${CXX}
          -DCMAKE_BUILD_TYPE=Release -DMPS_CONSUME=${MODE})
if(MODE STREQUAL "find_package")
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${MPS_BINARY_DIR} --prefix ${WORK_DIR}/prefix
                  RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "install of mps failed: ${rc}")
  endif()
  list(APPEND _args -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
else()
  list(APPEND _args -DMPS_SOURCE_DIR=${MPS_SOURCE_DIR})
endif()
foreach(step "${CMAKE_COMMAND};${_args}" "${CMAKE_COMMAND};--build;${WORK_DIR}/build" "${WORK_DIR}/build/app")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "downstream (${MODE}) step failed (${rc}): ${step}")
  endif()
endforeach()
