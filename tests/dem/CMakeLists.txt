# One executable for the engine's tests, which mirror src/dem's folders.
tilth_add_test(dem_test model_test.cpp box_test.cpp timestep_test.cpp repose_test.cpp
  fused_pass_test.cpp periodic_test.cpp
  contact/impact_test.cpp contact/friction_test.cpp contact/rolling_test.cpp
  neighbour/neighbour_test.cpp
  mesh/mesh_wall_force_test.cpp
  bonds/bond_test.cpp bonds/bond_timestep_test.cpp
  clumps/clump_test.cpp
  clamps/clamp_test.cpp
  drag/air_drag_test.cpp
  liquid/liquid_test.cpp liquid/liquid_parts_test.cpp
  bed/bed_test.cpp bed/factory_test.cpp bed/strew_test.cpp)
target_link_libraries(dem_test PRIVATE tilth_dem)
# test_scene.h (shared fixtures) from every subfolder.
target_include_directories(dem_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(mesh)
