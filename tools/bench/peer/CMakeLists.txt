# LIGGGHTS peer of the dense-bed benchmark: writes its data file and input script.
add_executable(dense_bed_liggghts_input dense_bed_liggghts_input.cpp)
# Why: the shared lattice header is included as "common/dense_bed_lattice.h".
target_include_directories(dense_bed_liggghts_input PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench)
target_link_libraries(dense_bed_liggghts_input PRIVATE tilth_warnings)
