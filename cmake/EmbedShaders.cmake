# Embed the GLSL files under shaders/ into the library as raw string literals (filament's way), so
# the binary never looks for them at run time. The generated source defines
# depict::gl::embedded_shader_sources(): name (path relative to shaders/) -> text.
set(DEPICT_SHADER_DIR ${CMAKE_CURRENT_LIST_DIR}/../shaders)

function(depict_embed_shaders out_var)
  file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS
       ${DEPICT_SHADER_DIR}/*.vert ${DEPICT_SHADER_DIR}/*.frag ${DEPICT_SHADER_DIR}/*.geom
       ${DEPICT_SHADER_DIR}/*.comp ${DEPICT_SHADER_DIR}/*.glsl)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${DEPICT_SHADER_DIR} -DOUT=${out}
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_shaders_run.cmake
    DEPENDS ${shader_files} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_shaders_run.cmake
    COMMENT "Embedding GLSL shaders"
    VERBATIM)
  set(${out_var} ${out} PARENT_SCOPE)
endfunction()
