# Bond force pass throughput on the SPEC M2 bonded soil (Google Benchmark).
add_executable(bench_bond_pass bond_pass_bench.cpp)
target_link_libraries(bench_bond_pass PRIVATE tilth_dem benchmark::benchmark tilth_warnings)
