tilth_add_test(photo_test photo_index_test.cpp)
target_link_libraries(photo_test PRIVATE tilth_photo)
# The photo pipeline on renders of a simulated bed (needs the renderer and a settled bed).
tilth_add_test(photo_render_test photo_render_test.cpp)
target_link_libraries(photo_render_test PRIVATE tilth_photo tilth_couple tilth_test_support)
