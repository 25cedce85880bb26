add_library(tilth_couple simulation.cpp)
target_link_libraries(tilth_couple PUBLIC tilth_mbd tilth_post PRIVATE tilth_warnings)
