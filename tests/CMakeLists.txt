# Tests mirror src/: tests/<module>/ tests src/<module>/.
# TILTH_TEST_DATA points the tests at the repository's models, meshes and scenes.
# tilth_add_test(NAME [COST seconds] SOURCES...): COST orders a clean build's ctest run
# (tests/app/CMakeLists.txt says why); every test of the program gets it.
function(tilth_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "COST" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main tilth_warnings)
  target_compile_definitions(${name} PRIVATE TILTH_SOURCE_DIR="${TILTH_SOURCE_DIR}")
  if(arg_COST)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES COST ${arg_COST})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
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
