tilth_add_test(study_test study_test.cpp)
target_link_libraries(study_test PRIVATE tilth_study tilth_test_support)
# The whole-study test runs the program itself.
add_dependencies(study_test tilth)
target_compile_definitions(study_test PRIVATE TILTH_PROGRAM="$<TARGET_FILE:tilth>")
tilth_add_test(doe_test doe_test.cpp)
target_link_libraries(doe_test PRIVATE tilth_study)
