# Tests mirror src/: tests/<module>/ tests src/<module>/.
# TILTH_TEST_DATA points the tests at the repository's models, meshes and scenes.
function(tilth_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main tilth_warnings)
  target_compile_definitions(${name} PRIVATE TILTH_SOURCE_DIR="${TILTH_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)

foreach(module core scene model mbd dem metrics photo couple render post report study api app scenes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST TILTH_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
# The Python module's tests (pytest), with the module built.
if(TARGET tilth_python)
  add_subdirectory(python)
endif()
