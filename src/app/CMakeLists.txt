add_library(tilth_app_lib commands.cpp render_command.cpp progress.cpp
  study_command.cpp export_command.cpp report_command.cpp photo_command.cpp)
target_compile_definitions(tilth_app_lib PUBLIC TILTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(tilth_app_lib PUBLIC tilth_api tilth_couple tilth_scene tilth_study tilth_report tilth_photo CLI11::CLI11 OpenMP::OpenMP_CXX PRIVATE tilth_warnings)

add_executable(tilth main.cpp)
target_link_libraries(tilth PRIVATE tilth_app_lib tilth_warnings)
# The program lands at build/tilth so README commands stay short.
set_target_properties(tilth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
