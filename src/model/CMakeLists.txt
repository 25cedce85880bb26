add_library(tilth_model urdf_loader.cpp mesh_loader.cpp kinematics.cpp compile.cpp bed_model.cpp
  link_pattern.cpp)
target_link_libraries(tilth_model PUBLIC tilth_core tilth_scene tilth_dem PRIVATE urdfdom::urdfdom_model assimp::assimp tilth_warnings)
