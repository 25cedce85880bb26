tilth_add_test(render_test renderer_test.cpp image_test.cpp)
target_link_libraries(render_test PRIVATE tilth_render)
