#include "depict/gl/program.h"

#include <epoxy/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include "depict/core/error.h"
#include "depict/gl/shader_source.h"

namespace depict::gl {
namespace {

GLenum stage_of(const std::string& file) {
    auto ends = [&](const char* ext) {
        std::string e(ext);
        return file.size() >= e.size() && file.compare(file.size() - e.size(), e.size(), e) == 0;
    };
    if (ends(".vert")) return GL_VERTEX_SHADER;
    if (ends(".frag")) return GL_FRAGMENT_SHADER;
    if (ends(".geom")) return GL_GEOMETRY_SHADER;
    if (ends(".comp")) return GL_COMPUTE_SHADER;
    throw GlError("shaders/" + file + ": unknown shader stage (use .vert .frag .geom .comp)");
}

unsigned build(const std::vector<std::string>& files,
               const std::map<std::string, std::string>& sources, const std::string& defines) {
    std::vector<GLuint> shaders;
    auto cleanup = [&] {
        for (GLuint s : shaders) glDeleteShader(s);
    };
    for (const auto& f : files) {
        GLenum stage = stage_of(f);
        PreprocessedSource src = preprocess(f, sources, defines);
        GLuint s = glCreateShader(stage);
        shaders.push_back(s);
        const char* text = src.text.c_str();
        glShaderSource(s, 1, &text, nullptr);
        glCompileShader(s);
        GLint ok = 0;
        glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            GLint len = 0;
            glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
            std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
            glGetShaderInfoLog(s, len, nullptr, log.data());
            cleanup();
            throw GlError("shader compile failed:\n" + map_info_log(log.c_str(), src.files));
        }
    }
    GLuint p = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(p, s);
    glLinkProgram(p);
    cleanup();
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
        std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
        glGetProgramInfoLog(p, len, nullptr, log.data());
        glDeleteProgram(p);
        std::string names;
        for (const auto& f : files) names += " shaders/" + f;
        throw GlError("shader link failed for" + names + ":\n" + log.c_str());
    }
    return p;
}

}  // namespace

Program::Program(const std::vector<std::string>& files)
    : Program(files, embedded_shader_sources()) {}

Program::Program(const std::vector<std::string>& files,
                 const std::map<std::string, std::string>& sources, const std::string& defines)
    : id_(build(files, sources, defines)) {}

Program::~Program() {
    if (id_) glDeleteProgram(id_);
}
Program::Program(Program&& o) noexcept : id_(o.id_), locations_(std::move(o.locations_)) {
    o.id_ = 0;
}
Program& Program::operator=(Program&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteProgram(id_);
        id_ = o.id_;
        locations_ = std::move(o.locations_);
        o.id_ = 0;
    }
    return *this;
}

void Program::use() const { glUseProgram(id_); }

int Program::location(const char* name) {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    int loc = glGetUniformLocation(id_, name);
    locations_.emplace(name, loc);
    return loc;
}

void Program::set(const char* name, int v) { glProgramUniform1i(id_, location(name), v); }
void Program::set(const char* name, float v) { glProgramUniform1f(id_, location(name), v); }
void Program::set(const char* name, const glm::ivec2& v) {
    glProgramUniform2i(id_, location(name), v.x, v.y);
}
void Program::set(const char* name, const glm::vec2& v) {
    glProgramUniform2fv(id_, location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::vec3& v) {
    glProgramUniform3fv(id_, location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::vec4& v) {
    glProgramUniform4fv(id_, location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::mat3& v) {
    glProgramUniformMatrix3fv(id_, location(name), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::mat4& v) {
    glProgramUniformMatrix4fv(id_, location(name), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set_array(const char* name, const std::vector<glm::vec4>& v) {
    if (v.empty()) return;
    glProgramUniform4fv(id_, location(name), static_cast<GLsizei>(v.size()),
                        glm::value_ptr(v.front()));
}

}  // namespace depict::gl
