add_executable(depict_cli
  main.cpp
  cli.cpp
  cmd_color.cpp
  cmd_render.cpp
  cmd_toon_texture.cpp
  cmd_draw.cpp
  cmd_lines.cpp
  cmd_simplify.cpp
  cmd_palette.cpp
  cmd_recolor.cpp
  cmd_analyze.cpp
  cmd_synth.cpp
  palette_args.cpp
  cmd_demo.cpp
)
set_target_properties(depict_cli PROPERTIES OUTPUT_NAME depict)
target_link_libraries(depict_cli PRIVATE depict depict_warnings CLI11::CLI11)
# The demo finds the sketches of shared/data next to the source tree.
target_compile_definitions(depict_cli PRIVATE DEPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(DEPICT_BUILD_VIEWER AND GLFW_FOUND)
  add_executable(depict_view view.cpp)
  set_target_properties(depict_view PROPERTIES OUTPUT_NAME depict-view)
  target_link_libraries(depict_view PRIVATE depict depict_warnings CLI11::CLI11 PkgConfig::GLFW
                        PkgConfig::EPOXY)
endif()
