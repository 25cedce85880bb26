# `import tilth` under pytest, from the build tree (PYTHONPATH=build/python), with the
# tilth program for the side-by-side runs.
add_test(NAME python.api
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.api PROPERTIES TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TILTH_BIN=$<TARGET_FILE:tilth>;TILTH_SOURCE_DIR=${TILTH_SOURCE_DIR}")
