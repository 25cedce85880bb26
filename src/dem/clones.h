// TILTH_DEM_CLONES: the attribute that compiles a hot loop once per x86-64 level.
#pragma once

// Why several clones: the hot loops vectorise 2 doubles wide on baseline x86-64 but 4 or 8
// wide with AVX2/AVX-512; the loader picks the clone for the CPU it runs on, so one binary
// runs everywhere. -ffp-contract=off (CMakeLists.txt) keeps FMA out, so every clone gives
// bitwise the same results as the baseline one.
// Clang (the fuzz build) gets one version: clang 14 cannot clone function templates.
#if defined(__x86_64__) && defined(__gnu_linux__) && !defined(__clang__) && \
    !defined(TILTH_DEM_NO_CLONES)
#define TILTH_DEM_CLONES \
  __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define TILTH_DEM_CLONES
#endif
