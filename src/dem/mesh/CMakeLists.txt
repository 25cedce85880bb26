# Triangle-mesh walls for the DEM: mesh adjacency, broad-phase grid, sphere contacts.
# Geometry only; the contact force law lives in src/dem.
add_library(tilth_dem_mesh closest_point.cpp mesh_grid.cpp triangle_mesh.cpp mesh_contact.cpp
  mesh_wall.cpp)
target_link_libraries(tilth_dem_mesh PUBLIC tilth_core PRIVATE tilth_warnings)
