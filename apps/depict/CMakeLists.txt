# The verbs as a library, so that `depict` and its alias `depict-view` (the studio) share them.
add_library(depict_cli_lib STATIC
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
  cmd_styles.cpp
  cmd_batch.cpp
  palette_args.cpp
  cmd_demo.cpp
  gallery.cpp
  gallery_page.cpp
)
target_link_libraries(depict_cli_lib PUBLIC depict depict_warnings CLI11::CLI11)
# The demo reads its sections from data/gallery and the sketches of shared/data next to the
# source tree.
target_compile_definitions(depict_cli_lib PRIVATE DEPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(DEPICT_BUILD_VIEWER AND GLFW_FOUND AND IMGUI_FOUND)
  target_sources(depict_cli_lib PRIVATE
    studio/studio.cpp studio/session.cpp studio/script.cpp studio/watch.cpp studio/panel.cpp
    studio/canvas.cpp studio/canvas_view.cpp studio/palette_tool.cpp studio/palette_view.cpp
    studio/pattern_tool.cpp studio/pattern_view.cpp)
  target_link_libraries(depict_cli_lib PUBLIC PkgConfig::GLFW PkgConfig::IMGUI PkgConfig::EPOXY
                        ${CMAKE_DL_LIBS})
  set(DEPICT_HAVE_STUDIO ON PARENT_SCOPE)
  set(DEPICT_HAVE_STUDIO ON)
else()
  target_sources(depict_cli_lib PRIVATE studio/unavailable.cpp)
  message(STATUS "depict studio: not built (needs GLFW and libimgui-dev)")
endif()

add_executable(depict_cli main.cpp)
set_target_properties(depict_cli PROPERTIES OUTPUT_NAME depict)
target_link_libraries(depict_cli PRIVATE depict_cli_lib depict_warnings)

if(DEPICT_HAVE_STUDIO)
  add_executable(depict_view view_main.cpp)
  set_target_properties(depict_view PROPERTIES OUTPUT_NAME depict-view)
  target_link_libraries(depict_view PRIVATE depict_cli_lib depict_warnings)
endif()
