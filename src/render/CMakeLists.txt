# Off-screen renderer (OSMesa, GL 4.5 core): spheres, meshes, box outlines, overlays, PNG.
# Why only libOSMesa: linking libGL (GLVND) as well makes GL_VERSION null (STACK.md).
add_library(tilth_render camera.cpp colour_map.cpp font.cpp image.cpp gl_context.cpp overlay.cpp
  renderer.cpp)
target_include_directories(tilth_render PUBLIC ${TILTH_SOURCE_DIR}/src)
target_compile_definitions(tilth_render PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(tilth_render PUBLIC tilth_core PRIVATE PkgConfig::OSMESA PNG::PNG
  tilth_warnings)
# Why alone in a unity build: Renderer::Impl holds types of the file's anonymous namespace,
# which GCC flags (-Wsubobject-linkage) once other files share the translation unit.
set_source_files_properties(renderer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
