tilth_add_test(post_test steady_test.cpp)
target_link_libraries(post_test PRIVATE tilth_post)
# tools/logs/log_means.py: a log's window means without a rerun (docs/models/m1_machine.md).
find_program(TILTH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME log_means.window_means
  COMMAND ${TILTH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/log_means_test.py
          ${TILTH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/log_means)
