# tilth's side of the dense-bed benchmark (issue 3): timed steps of the 87,120-sphere bed
# built from the shared lattice (tools/bench/common/dense_bed_lattice.h).
add_executable(dense_bed_bench dense_bed_bench.cpp)
target_include_directories(dense_bed_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(dense_bed_bench PRIVATE tilth_dem benchmark::benchmark tilth_warnings)
