# Tests of the tilth program as a whole: the real binary run on malformed inputs.
tilth_add_test(app_bad_input_test bad_input_test.cpp)
target_compile_definitions(app_bad_input_test PRIVATE TILTH_BIN="$<TARGET_FILE:tilth>")
add_dependencies(app_bad_input_test tilth)

tilth_add_test(app_render_command_test render_command_test.cpp)
target_compile_definitions(app_render_command_test PRIVATE TILTH_BIN="$<TARGET_FILE:tilth>")
target_link_libraries(app_render_command_test PRIVATE tilth_dem tilth_render tilth_test_support)
add_dependencies(app_render_command_test tilth)

tilth_add_test(app_signal_test signal_test.cpp)
target_compile_definitions(app_signal_test PRIVATE TILTH_BIN="$<TARGET_FILE:tilth>")
target_link_libraries(app_signal_test PRIVATE tilth_test_support yaml-cpp)
add_dependencies(app_signal_test tilth)

# One ctest for the whole program, not one per test: the M1-unit tests share one prepared
# bed and one straight run (their suite's set-up), which per-test processes would repeat.
add_executable(app_resume_test resume_test.cpp)
target_link_libraries(app_resume_test PRIVATE GTest::gtest_main tilth_warnings tilth_test_support
  yaml-cpp)
target_compile_definitions(app_resume_test PRIVATE TILTH_SOURCE_DIR="${TILTH_SOURCE_DIR}"
  TILTH_BIN="$<TARGET_FILE:tilth>")
add_dependencies(app_resume_test tilth)
add_test(NAME app_resume_test COMMAND app_resume_test)
# COST: the longest tests start first (a clean build has no timings of its own for ctest to
# order by; last measured seconds), so none of them is left running alone at the end.
set_tests_properties(app_resume_test PROPERTIES TIMEOUT 900 COST 60)
