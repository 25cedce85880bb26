# ParaView output benchmark: building and writing a bed's particle file (issue 18 asks at
# most 1 s for 600k particles); wall-clock time because the cost is the file system's too.
add_executable(bench_paraview bench_paraview.cpp)
target_link_libraries(bench_paraview PRIVATE tilth_couple benchmark::benchmark tilth_warnings)
