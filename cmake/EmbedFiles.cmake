# Embed source-tree files into the library as raw string literals (filament's way for shaders),
# so the binary never looks for them at run time:
#   shaders/  -> depict::gl::embedded_shader_sources()     (GLSL, with #include resolved later)
#   data/styles/ -> depict::scene::builtin_style_documents()  (style presets: --style NAME)
set(DEPICT_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_files_run.cmake)

function(depict_embed_files out_var name dir patterns header namespace function)
  set(globs "")
  foreach(p IN LISTS patterns)
    list(APPEND globs ${dir}/${p})
  endforeach()
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${globs})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${name}.cpp)
  string(REPLACE ";" "|" patterns_arg "${patterns}")  # ';' does not survive the command line
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DDIR=${dir} "-DPATTERNS=${patterns_arg}" -DOUT=${out}
            -DHEADER=${header} -DNAMESPACE=${namespace} -DFUNCTION=${function}
            -P ${DEPICT_EMBED_SCRIPT}
    DEPENDS ${files} ${DEPICT_EMBED_SCRIPT}
    COMMENT "Embedding ${name}"
    VERBATIM)
  set(${out_var} ${out} PARENT_SCOPE)
endfunction()
