# tilth_dem: the discrete-element engine (State/Model, contact laws, neighbours, walls,
# integrator, time step, bed preparation). Knows nothing of Bullet (DESIGN.md).
# Triangle-mesh wall geometry (src/dem/mesh); the force law is applied in mesh_walls.cpp.
add_subdirectory(mesh)
add_library(tilth_dem model.cpp state.cpp neighbour.cpp step.cpp timestep.cpp bed.cpp
  mesh_walls.cpp liquid.cpp factory.cpp bonds.cpp bond_form.cpp
  tube.cpp clump_template.cpp clumps.cpp clump_motion.cpp strew.cpp bond_timestep.cpp)
target_link_libraries(tilth_dem PUBLIC tilth_core tilth_dem_mesh OpenMP::OpenMP_CXX
  PRIVATE tilth_warnings)
# -fno-math-errno -fno-trapping-math: sqrt without the errno branch and selects instead of
# branches, so the batched contact loop vectorises (tilth uses neither errno nor FP traps).
target_compile_options(tilth_dem PRIVATE -O3 -fno-math-errno -fno-trapping-math
  -ffp-contract=off)
# Why an option, off by default: -march=native made the dense-bed benchmark ~30 % faster on
# one AVX-512 machine but 2.4x slower on another (AMD Zen 5 VM, 2026-12-16: 7.5e6 against
# 1.78e7 particle-steps/s, same state hash), and its binaries only run on CPUs like the
# build machine's. The hot loops carry target_clones instead (step.cpp). Measure first.
option(TILTH_DEM_NATIVE "Build the DEM engine for the build machine's CPU (-march=native)" OFF)
if(TILTH_DEM_NATIVE)
  target_compile_options(tilth_dem PRIVATE -march=native)
endif()
