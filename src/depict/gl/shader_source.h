#pragma once
//! \file GLSL sources: the files under shaders/, embedded at build time, and the `#include`
//! preprocessing that pulls in shared snippets with `#line` directives so that compiler
//! messages point at the right file and line.

#include <map>
#include <string>
#include <vector>

namespace depict::gl {

//! \brief Every file under shaders/, by path relative to it ("toon.frag", "common/light.glsl").
const std::map<std::string, std::string>& embedded_shader_sources();

struct PreprocessedSource {
    std::string text;
    std::vector<std::string> files;  //!< files[i] is GLSL source-string number i in #line
};

//! \brief Expand `#include "path"` (relative to shaders/, each file at most once) in `name`;
//! `defines` (lines such as "#define LAYERS 2\n") go right after the #version line, so one
//! file can be compiled into specialised variants.
//! \throw GlError for a missing file or an include cycle.
PreprocessedSource preprocess(
    const std::string& name,
    const std::map<std::string, std::string>& sources = embedded_shader_sources(),
    const std::string& defines = "");

//! \brief Rewrite a driver's info log (Mesa "0:12(5): error", NVIDIA "0(12) : error") so each
//! message starts with "shaders/FILE:LINE:".
std::string map_info_log(const std::string& log, const std::vector<std::string>& files);

}  // namespace depict::gl
