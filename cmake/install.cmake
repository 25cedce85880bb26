# cmake --install: the tilth program, libtilth.so with the public headers (include/tilth)
# and the CMake package an outside project finds with find_package(tilth) and links as
# tilth::tilth (docs/api.md). The Python module installs itself (src/python).
include(CMakePackageConfigHelpers)
install(TARGETS tilth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS tilth_library EXPORT tilthTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/tilth DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(TILTH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tilth)
install(EXPORT tilthTargets NAMESPACE tilth:: DESTINATION ${TILTH_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tilthConfig.cmake.in
  ${CMAKE_BINARY_DIR}/tilthConfig.cmake INSTALL_DESTINATION ${TILTH_CMAKE_DIR})
# Same minor version: the API is stable within a minor release (docs/api.md).
write_basic_package_version_file(${CMAKE_BINARY_DIR}/tilthConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/tilthConfig.cmake ${CMAKE_BINARY_DIR}/tilthConfigVersion.cmake
  DESTINATION ${TILTH_CMAKE_DIR})
