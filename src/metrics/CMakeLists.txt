# tilth_metrics: the published metrics, computed from counts so that the simulation
# (particles) and photographs (pixels) share one code (docs/metrics.md).
add_library(tilth_metrics mixing_index.cpp sampling_space.cpp surface_layer.cpp throwing.cpp
  seedbed.cpp)
target_link_libraries(tilth_metrics PUBLIC tilth_core PRIVATE tilth_warnings)
