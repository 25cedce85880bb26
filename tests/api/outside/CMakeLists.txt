# An outside project: finds the installed tilth package and links tilth::tilth, nothing
# else (tests/api/install_test.sh builds and runs it).
cmake_minimum_required(VERSION 3.25)
project(tilth_outside LANGUAGES CXX)
find_package(tilth 0.1 REQUIRED)
add_executable(outside main.cpp)
target_link_libraries(outside PRIVATE tilth::tilth)
