# Tests of the tilth program as a whole: the real binary run on malformed inputs.
tilth_add_test(app_bad_input_test bad_input_test.cpp)
target_compile_definitions(app_bad_input_test PRIVATE TILTH_BIN="$<TARGET_FILE:tilth>")
add_dependencies(app_bad_input_test tilth)
