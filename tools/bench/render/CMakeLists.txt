# Renderer benchmark: a 600k-sphere bed at 1920x1080 to PNG, and scaling with particles
# and pixels (Google Benchmark, wall-clock time because llvmpipe draws on its own threads).
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE tilth_render benchmark::benchmark tilth_warnings)
