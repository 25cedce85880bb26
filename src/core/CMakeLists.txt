add_library(tilth_core error.cpp units.cpp byte_io.cpp)
target_include_directories(tilth_core PUBLIC ${TILTH_SOURCE_DIR}/src ${TILTH_SOURCE_DIR}/include)
target_link_libraries(tilth_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE tilth_warnings)
