add_library(tilth_scene document.cpp reader.cpp parse_scene.cpp parse_bed.cpp parse_metrics.cpp parse_sources.cpp parse_param_limits.cpp
  parse_bonded.cpp parse_clumps.cpp)
target_link_libraries(tilth_scene PUBLIC tilth_core yaml-cpp PRIVATE tilth_warnings)
