# cli/CMakeLists.txt — the brdfgen executable.
add_library(brdfgen_cli STATIC emit_command.cpp list_command.cpp output_files.cpp scene_selection.cpp
  scene_specialization.cpp term_selection.cpp
  verify_command.cpp report_command.cpp)
target_link_libraries(brdfgen_cli PUBLIC brdfgen_scene brdfgen_verify brdfgen_emit brdfgen_spec brdfgen_ir CLI11::CLI11 fmt::fmt)
add_executable(brdfgen main.cpp)
target_link_libraries(brdfgen PRIVATE brdfgen_cli)
