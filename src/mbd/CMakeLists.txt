add_library(tilth_mbd multibody.cpp)
target_link_libraries(tilth_mbd PUBLIC tilth_model PRIVATE PkgConfig::BULLET tilth_warnings)
