cmake_minimum_required(VERSION 3.25)
project(tilth VERSION 0.1.0 LANGUAGES CXX)

# Why: every timed or demo run must be optimised; tests may pick Debug explicitly.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Why: the same objects go into the program and into libtilth.so (the public API, Python).
# -fno-semantic-interposition keeps GCC inlining across functions as in a non-PIC build.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()

option(TILTH_WERROR "Treat compiler warnings as errors" OFF)
option(TILTH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TILTH_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(TILTH_SKIP_MODULES "" CACHE STRING "Modules under src/ not to build (development aid)")
option(TILTH_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(TILTH_FUZZ "Build the libFuzzer harnesses of tools/fuzz (clang; implies TILTH_SANITIZE)" OFF)

find_package(PkgConfig REQUIRED)
# Why: Debian ships both precisions; only this module adds BT_USE_DOUBLE_PRECISION (STACK.md).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS headers)   # Boost.Math: the F and t distributions of tilth study
find_package(Threads REQUIRED)
# OpenCV (tilth photo-index): Debian's per-module packages ship no CMake or pkg-config file
# of their own (that is libopencv-dev's, which brings all of OpenCV), so the three modules
# are found by hand.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(cv core imgproc imgcodecs)
  find_library(OPENCV_${cv}_LIBRARY opencv_${cv} REQUIRED)
  list(APPEND OPENCV_LIBRARIES ${OPENCV_${cv}_LIBRARY})
endforeach()
add_library(tilth_opencv INTERFACE)
target_include_directories(tilth_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(tilth_opencv INTERFACE ${OPENCV_LIBRARIES})

# Warnings for our own targets only (not for third-party headers included as SYSTEM).
add_library(tilth_warnings INTERFACE)
target_compile_options(tilth_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
if(TILTH_WERROR)
  target_compile_options(tilth_warnings INTERFACE -Werror)
endif()
if(TILTH_FUZZ)
  set(TILTH_SANITIZE ON)
endif()
if(TILTH_SANITIZE)
  target_compile_options(tilth_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(tilth_warnings INTERFACE -fsanitize=address,undefined)
endif()

# tilth_embed(TARGET SYMBOL FILE): FILE's bytes as tilth::embedded::SYMBOL (a
# std::string_view) in TARGET, regenerated when FILE changes (cmake/embed_file.cmake).
function(tilth_embed target symbol file)
  get_filename_component(input ${file} ABSOLUTE)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cpp)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
    DEPENDS ${input} ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()

if(TILTH_FUZZ)
  # Coverage for libFuzzer in every tilth library; the harnesses link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(TILTH_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
include(GNUInstallDirs)
add_subdirectory(src)
option(TILTH_PYTHON "Build the Python module (import tilth; pybind11)" ON)
if(TILTH_PYTHON AND NOT TILTH_FUZZ)
  # Debian's Python, the one python3-numpy, python3-pytest and python3-matplotlib are
  # installed for (not another python3 earlier in PATH), unless the caller names one.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(src/python)
endif()
include(cmake/install.cmake)
if(TILTH_FUZZ)
  add_subdirectory(tools/fuzz)
endif()

if(TILTH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
# Mesh and model generators (parametric sources of the committed STL/URDF files).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/meshgen/CMakeLists.txt AND NOT meshgen IN_LIST TILTH_SKIP_MODULES)
  add_subdirectory(tools/meshgen)
endif()
# Study programs (tools/studies): measured trades, built with the rest.
add_subdirectory(tools/studies)
if(TILTH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(tools/bench)
endif()
