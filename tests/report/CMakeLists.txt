tilth_add_test(report_test report_test.cpp)
target_link_libraries(report_test PRIVATE tilth_report tilth_test_support)
# The page in a real browser (headless Chromium): loads without script errors, every
# chart drawn and every image shown, under 3 MB for a 20 s run; a study's page too.
find_program(TILTH_CHROMIUM chromium REQUIRED)
find_program(TILTH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME report.in_browser
  COMMAND ${TILTH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_report_in_browser.py
          $<TARGET_FILE:tilth> ${TILTH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/in_browser
          ${TILTH_CHROMIUM})
set_tests_properties(report.in_browser PROPERTIES TIMEOUT 300 COST 45)  # COST: tests/app
