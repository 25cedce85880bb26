# One CMake library per module; dependencies stated here keep the boundaries of DESIGN.md:
# dem knows nothing of Bullet, mbd knows nothing of particles, couple joins them.
foreach(module core scene model mbd dem couple render post report study app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST TILTH_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
