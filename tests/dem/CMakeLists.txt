tilth_add_test(dem_test model_test.cpp impact_test.cpp friction_test.cpp box_test.cpp
  timestep_test.cpp bed_test.cpp repose_test.cpp mesh_wall_force_test.cpp fused_pass_test.cpp
  bond_test.cpp liquid_test.cpp factory_test.cpp clump_test.cpp bond_timestep_test.cpp
  neighbour_test.cpp)
target_link_libraries(dem_test PRIVATE tilth_dem)

add_subdirectory(mesh)
