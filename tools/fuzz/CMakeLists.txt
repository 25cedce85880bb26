# libFuzzer harnesses (clang): cmake -DCMAKE_CXX_COMPILER=clang++ -DTILTH_FUZZ=ON; see
# docs/reliability.md and tools/fuzz/run.sh. Each reads one kind of input tilth accepts.
foreach(target scene units urdf stl bed study)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE TILTH_SOURCE_DIR="${TILTH_SOURCE_DIR}")
  target_link_libraries(fuzz_${target} PRIVATE tilth_warnings)
endforeach()
target_link_libraries(fuzz_scene PRIVATE tilth_app_lib)
target_link_libraries(fuzz_units PRIVATE tilth_core)
target_link_libraries(fuzz_urdf PRIVATE tilth_model)
target_link_libraries(fuzz_stl PRIVATE tilth_model)
target_link_libraries(fuzz_bed PRIVATE tilth_dem)
target_link_libraries(fuzz_study PRIVATE tilth_study)
