add_library(tilth_post csv_log.cpp json.cpp steady.cpp vtk_xml.cpp paraview_state.cpp markup.cpp)
target_link_libraries(tilth_post PUBLIC tilth_core PRIVATE yaml-cpp tilth_warnings)
tilth_embed(tilth_post paraview_state_pvsm paraview_state.pvsm.in)
