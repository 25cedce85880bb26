add_library(tilth_test_support STATIC scene_fixture.cpp)
target_include_directories(tilth_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(tilth_test_support PRIVATE TILTH_SOURCE_DIR="${TILTH_SOURCE_DIR}")
target_link_libraries(tilth_test_support PUBLIC tilth_model PRIVATE tilth_warnings)
