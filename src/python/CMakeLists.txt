# `import tilth` (src/python/bindings.cpp): built into build/python, importable from there
# (PYTHONPATH=build/python) and installed with the library; it links libtilth.so.
find_package(pybind11 2.10 REQUIRED CONFIG)
# NO_EXTRAS: no LTO for a thin wrapper (the work is in libtilth.so), a faster build.
pybind11_add_module(tilth_python MODULE NO_EXTRAS bindings.cpp)
target_link_libraries(tilth_python PRIVATE tilth::tilth tilth_warnings)
set(TILTH_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
  CACHE STRING "Where the Python module is installed, under the prefix")
set_target_properties(tilth_python PROPERTIES OUTPUT_NAME tilth
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  # Installed under lib/pythonX.Y/dist-packages: libtilth.so is two folders up.
  INSTALL_RPATH "$ORIGIN/../..")
install(TARGETS tilth_python LIBRARY DESTINATION ${TILTH_PYTHON_DIR})
