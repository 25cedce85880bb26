# tilth_meshgen: the parametric source of meshes/{m1_tossing,m1_machine,rigs}/*.stl and
# models/{m1_tossing,m1_machine,rigs}/*.urdf.
add_library(tilth_meshgen_lib STATIC mesh.cpp fourbar.cpp m1_model.cpp m1_machine.cpp
  m4_side_throw.cpp m2_rotor.cpp m2_blade_file.cpp test_rigs.cpp bending_rig.cpp rotary_rig.cpp)
target_include_directories(tilth_meshgen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tilth_meshgen_lib PUBLIC tilth_core tilth_scene PRIVATE tilth_warnings)

add_executable(tilth_meshgen main.cpp)
target_link_libraries(tilth_meshgen PRIVATE tilth_meshgen_lib tilth_warnings)

if(TILTH_BUILD_TESTS)
  # Why: the top level adds this folder before its own enable_testing(); without this the
  # top-level ctest does not descend into tools/meshgen.
  enable_testing()
  add_subdirectory(tests)
endif()
