add_library(tilth_couple simulation.cpp frame_probe.cpp particle_fields.cpp paraview_probe.cpp link_walls.cpp clamps.cpp bed_source.cpp sources.cpp
  wall_clearance.cpp log_columns.cpp checkpoint.cpp mixing_metric.cpp mixing_views.cpp
  landing.cpp throwing_metric.cpp region_mass.cpp seedbed_metric.cpp)
target_link_libraries(tilth_couple PUBLIC tilth_mbd tilth_post tilth_render tilth_metrics PRIVATE tilth_warnings)
