add_library(tilth_mbd multibody.cpp)
target_link_libraries(tilth_mbd PUBLIC tilth_model PRIVATE PkgConfig::BULLET tilth_warnings)
# Why alone in a unity build: Multibody::Impl holds types of the file's anonymous namespace,
# which GCC flags (-Wsubobject-linkage) once other files share the translation unit.
set_source_files_properties(multibody.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
