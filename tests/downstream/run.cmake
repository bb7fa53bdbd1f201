# Driven by CTest: builds and runs the downstream project in MODE
# (find_package: install mps into a private prefix first, and also build and
# run every C++ snippet of README.md; add_subdirectory).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(_args -S ${MPS_SOURCE_DIR}/tests/downstream -B ${WORK_DIR}/build -DCMAKE_CXX_COMPILER=${CXX}
          -DCMAKE_BUILD_TYPE=Release -DMPS_CONSUME=${MODE})
set(_run ${WORK_DIR}/build/app ${WORK_DIR}/build/custom_components)
if(MODE STREQUAL "find_package")
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${MPS_BINARY_DIR} --prefix ${WORK_DIR}/prefix
                  RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "install of mps failed: ${rc}")
  endif()
  execute_process(COMMAND ${PYTHON} ${MPS_SOURCE_DIR}/tests/downstream/extract_snippets.py
                          ${MPS_SOURCE_DIR}/README.md ${WORK_DIR}/snippets RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "extracting the README snippets failed: ${rc}")
  endif()
  file(GLOB _snippets ${WORK_DIR}/snippets/snippet_*.cpp)
  foreach(_s IN LISTS _snippets)
    get_filename_component(_n ${_s} NAME_WE)
    list(APPEND _run ${WORK_DIR}/build/${_n})
  endforeach()
  list(APPEND _args -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DMPS_SNIPPETS_DIR=${WORK_DIR}/snippets)
else()
  list(APPEND _args -DMPS_SOURCE_DIR=${MPS_SOURCE_DIR})
endif()
foreach(step "${CMAKE_COMMAND};${_args}" "${CMAKE_COMMAND};--build;${WORK_DIR}/build;-j2" ${_run})
  execute_process(COMMAND ${step} WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "downstream (${MODE}) step failed (${rc}): ${step}")
  endif()
endforeach()
