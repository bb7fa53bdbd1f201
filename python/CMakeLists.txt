# The Python module `mps` for Debian's /usr/bin/python3 (pybind11).
pybind11_add_module(mps_python mps_module.cpp)
set_target_properties(mps_python PROPERTIES OUTPUT_NAME mps)
target_link_libraries(mps_python PRIVATE mps::mps)
mps_project_target(mps_python)
# Debian's layout: PREFIX/lib/python3/dist-packages (on sys.path for /usr).
install(TARGETS mps_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
