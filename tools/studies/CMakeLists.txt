# Study programs: measure a trade (accuracy against speed) and print it; never tests.
add_executable(straw_dt straw_dt/straw_dt.cpp)
target_link_libraries(straw_dt PRIVATE tilth_dem tilth_warnings)
add_executable(repose_scale repose_scale/repose_scale.cpp)
target_link_libraries(repose_scale PRIVATE tilth_dem tilth_warnings)
