# Sphere-mesh query throughput (broad + narrow phase), Google Benchmark.
add_executable(bench_mesh_query mesh_query_bench.cpp)
target_link_libraries(bench_mesh_query PRIVATE tilth_dem_mesh benchmark::benchmark tilth_warnings)
