# One CMake library per module; dependencies stated here keep the boundaries of DESIGN.md:
# dem knows nothing of Bullet, mbd knows nothing of particles, couple joins them.
# Unity builds (several sources per compiler run) for the libraries: their headers (Eigen,
# Bullet, yaml-cpp, fmt) are parsed once per batch instead of once per file, which cuts the
# test command's two builds (Release and sanitized) by minutes on two cores. The tests stay
# one file per compiler run (their file-local helpers share names). Off with
# -DTILTH_UNITY=OFF, e.g. to see a compile error in its own file.
option(TILTH_UNITY "Unity builds for the libraries under src/" ON)
set(CMAKE_UNITY_BUILD ${TILTH_UNITY})
foreach(module core scene model mbd dem metrics photo couple render post report study api app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST TILTH_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
