add_library(tilth_couple simulation.cpp frame_probe.cpp)
target_link_libraries(tilth_couple PUBLIC tilth_mbd tilth_post tilth_render PRIVATE tilth_warnings)
