# tilth_dem: the discrete-element engine. Knows nothing of Bullet (DESIGN.md). The step and
# what every family shares (Model, State, time step) sit here; each physics family has its
# folder: contact (laws, kernel, batches), neighbour (grid and lists), mesh (moving
# triangle-mesh walls), bonds, clumps, clamps (particles held by a body), liquid, drag (air),
# bed (fill, settle, strew, tube, files).
# Triangle-mesh geometry is its own library (src/dem/mesh); mesh/mesh_walls.cpp applies the
# contact law to it and belongs to tilth_dem.
add_subdirectory(mesh)
add_library(tilth_dem model.cpp state.cpp state_io.cpp step.cpp step_failure.cpp timestep.cpp
  neighbour/neighbour.cpp
  mesh/mesh_walls.cpp
  liquid/liquid.cpp liquid/liquid_parts.cpp
  bonds/bonds.cpp bonds/bond_form.cpp bonds/bond_timestep.cpp
  clumps/clump_template.cpp clumps/clumps.cpp clumps/clump_motion.cpp
  clamps/clamp.cpp
  drag/air_drag.cpp
  bed/bed.cpp bed/factory.cpp bed/repose.cpp bed/strew.cpp bed/tube.cpp)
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
