# Tests of the mesh generator (M1 unit, M1 machine, M2 and M4 devices and rigs): mass properties against closed forms, the URDF's zero pose
# and kinematics, determinism, and that the committed files equal a fresh generation.
find_package(GTest REQUIRED)
include(GoogleTest)
# Why a fallback: the top level adds tools/meshgen before it defines tilth_add_test.
function(meshgen_add_test name)
  if(COMMAND tilth_add_test)
    tilth_add_test(${name} ${ARGN})
  else()
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE GTest::gtest_main tilth_warnings)
    target_compile_definitions(${name} PRIVATE TILTH_SOURCE_DIR="${TILTH_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

meshgen_add_test(meshgen_mesh_test mesh_test.cpp)
target_link_libraries(meshgen_mesh_test PRIVATE tilth_meshgen_lib)

meshgen_add_test(meshgen_model_test model_test.cpp m1_machine_test.cpp m4_side_throw_test.cpp
  m2_rotor_test.cpp)
target_link_libraries(meshgen_model_test PRIVATE tilth_meshgen_lib urdfdom::urdfdom_model)

meshgen_add_test(meshgen_rigs_test rigs_test.cpp rotary_rig_test.cpp)
target_link_libraries(meshgen_rigs_test PRIVATE tilth_meshgen_lib urdfdom::urdfdom_model)

# The committed meshes/ and models/ files must be exactly what the generator writes now.
add_test(NAME meshgen_committed_files_match
  COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:tilth_meshgen> -DREPO=${TILTH_SOURCE_DIR}
          -DTMP=${CMAKE_CURRENT_BINARY_DIR}/regenerated
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_committed.cmake)

# M2's blade file: the committed one and the bad-input cases (the real binary on bad_input/).
meshgen_add_test(meshgen_m2_blade_file_test m2_blade_file_test.cpp)
target_link_libraries(meshgen_m2_blade_file_test PRIVATE tilth_meshgen_lib)
target_compile_definitions(meshgen_m2_blade_file_test PRIVATE
  TILTH_MESHGEN_BIN="$<TARGET_FILE:tilth_meshgen>")
add_dependencies(meshgen_m2_blade_file_test tilth_meshgen)
