# Cost of the machine-bed coupling (issue 4): scenes/tine_draft.yaml coupled with k = 1
# against the DEM alone with the tine's wall moved by prescribed motion, Google Benchmark.
add_executable(bench_coupling coupling_bench.cpp)
target_link_libraries(bench_coupling PRIVATE tilth_couple benchmark::benchmark tilth_warnings)
target_compile_definitions(bench_coupling PRIVATE TILTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
