# libdepict: one library, its modules in folders (DESIGN.md "Layout"). Dependencies point one
# way: core <- color, image <- mesh <- scene <- gl <- render.
depict_embed_files(DEPICT_EMBEDDED_SHADERS shaders ${PROJECT_SOURCE_DIR}/shaders
  "*.vert;*.frag;*.geom;*.comp;*.glsl" depict/gl/shader_source.h depict::gl embedded_shader_sources)
depict_embed_files(DEPICT_EMBEDDED_STYLES styles ${PROJECT_SOURCE_DIR}/data/styles
  "*.json" depict/scene/style.h depict::scene builtin_style_documents)
depict_embed_files(DEPICT_EMBEDDED_TOON toon_textures ${PROJECT_SOURCE_DIR}/data/toon
  "*.json" depict/render/toon/toon_texture.h depict::render builtin_toon_texture_specs)

add_library(depict
  core/check.cpp
  core/error.cpp
  core/file.cpp
  core/log.cpp
  core/progress.cpp
  core/memory.cpp
  core/isolate.cpp
  core/background.cpp
  color/spaces.cpp
  color/difference.cpp
  color/terms.cpp
  image/image.cpp
  image/io.cpp
  image/exr.cpp
  image/video.cpp
  image/filter.cpp
  image/draw.cpp
  mesh/mesh.cpp
  mesh/io.cpp
  mesh/particles.cpp
  mesh/procedural.cpp
  mesh/abstract_shapes.cpp
  mesh/curvature.cpp
  scene/animation.cpp
  scene/camera.cpp
  scene/camera_path.cpp
  scene/object_motion.cpp
  scene/shot.cpp
  scene/light.cpp
  scene/style.cpp
  scene/style_schema.cpp
  scene/scene_document.cpp
  gl/context.cpp
  gl/shader_source.cpp
  gl/program.cpp
  gl/texture.cpp
  gl/framebuffer.cpp
  gl/mesh_buffer.cpp
  geom/polyline.cpp
  geom/hausdorff.cpp
  geom/box.cpp
  geom/delaunay.cpp
  geom/region.cpp
  drawing/drawing.cpp
  drawing/scap.cpp
  drawing/hershey.cpp
  drawing/raster.cpp
  drawing/svg_path.cpp
  drawing/svg_read.cpp
  drawing/svg_write.cpp
  render/frame.cpp
  render/style_renderer.cpp
  render/sequence.cpp
  render/scene_renderer.cpp
  render/passes.cpp
  render/toon/toon_ramp.cpp
  render/toon/toon_renderer.cpp
  render/toon/toon_texture.cpp
  render/toon/xtoon.cpp
  render/lines/lines.cpp
  render/patterns/pattern_frame.cpp
  render/patterns/pattern_renderer.cpp
  render/painterly/painterly.cpp
  simplify/epsilon_line.cpp
  simplify/cluster.cpp
  simplify/simplify.cpp
  simplify/scale.cpp
  palette/mean_shift.cpp
  palette/palette.cpp
  palette/fit.cpp
  palette/palette_io.cpp
  palette/pictures.cpp
  palette/recolor.cpp
  synth/analysis.cpp
  synth/synthesis.cpp
  synth/statistics.cpp
  ${DEPICT_EMBEDDED_SHADERS}
  ${DEPICT_EMBEDDED_STYLES}
  ${DEPICT_EMBEDDED_TOON}
)
target_include_directories(depict PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(depict PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL
                           DEPICT_VERSION="${PROJECT_VERSION}")
target_link_libraries(depict
  PUBLIC fmt::fmt TBB::tbb glm::glm Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE depict_warnings pugixml::pugixml assimp::assimp ZLIB::ZLIB PkgConfig::EPOXY PkgConfig::EGL PkgConfig::STB
          Threads::Threads PkgConfig::CAIRO OpenEXR::OpenEXR)
if(GLFW_FOUND)
  target_link_libraries(depict PRIVATE PkgConfig::GLFW)
  target_compile_definitions(depict PRIVATE DEPICT_HAVE_GLFW=1)
endif()
set_target_properties(depict PROPERTIES POSITION_INDEPENDENT_CODE ON)
