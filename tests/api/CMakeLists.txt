# The public API from outside: the C++ test includes tilth/tilth.h only and links
# libtilth.so; the install test builds a separate project against an installed tree; the
# Python tests drive the module with pytest.
tilth_add_test(api_test api_test.cpp)
target_link_libraries(api_test PRIVATE tilth::tilth)
target_compile_definitions(api_test PRIVATE TILTH_VERSION="${PROJECT_VERSION}")

add_test(NAME api.install_and_find_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/outside ${TILTH_SOURCE_DIR}
          $<$<TARGET_EXISTS:tilth_python>:${Python3_EXECUTABLE}>)
set_tests_properties(api.install_and_find_package PROPERTIES TIMEOUT 300)
