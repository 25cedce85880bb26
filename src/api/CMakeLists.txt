# The public API (include/tilth): one set of objects in two libraries, the static archive
# the tilth program and the tests link (tilth_api, with the rest of src/ as static
# libraries) and libtilth.so for outside programs and Python (tilth_library, exported as
# tilth::tilth; its interface is include/tilth alone: no Bullet, yaml-cpp or Eigen).
add_library(tilth_api_objects OBJECT scene.cpp simulation.cpp summary.cpp library.cpp)
target_include_directories(tilth_api_objects PUBLIC
  $<BUILD_INTERFACE:${TILTH_SOURCE_DIR}/include>)
target_compile_definitions(tilth_api_objects PRIVATE TILTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(tilth_api_objects PUBLIC tilth_couple tilth_scene tilth_report
  OpenMP::OpenMP_CXX PRIVATE tilth_warnings)

add_library(tilth_api STATIC $<TARGET_OBJECTS:tilth_api_objects>)
target_link_libraries(tilth_api PUBLIC tilth_api_objects)

add_library(tilth_library SHARED $<TARGET_OBJECTS:tilth_api_objects>)
add_library(tilth::tilth ALIAS tilth_library)
set_target_properties(tilth_library PROPERTIES OUTPUT_NAME tilth EXPORT_NAME tilth
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  INSTALL_RPATH "")
target_include_directories(tilth_library PUBLIC
  $<BUILD_INTERFACE:${TILTH_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(tilth_library PUBLIC cxx_std_20)
target_link_libraries(tilth_library PRIVATE tilth_couple tilth_scene tilth_report
  OpenMP::OpenMP_CXX)
# Calls inside the library bind to its own functions (no lookup through the PLT): the
# same code as the static program.
target_link_options(tilth_library PRIVATE -Wl,-Bsymbolic-functions)
