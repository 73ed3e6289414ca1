#pragma once
//! \file Shader programs built from the embedded GLSL files.

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace depict::gl {

class Program {
  public:
    //! \brief Compile and link the given stages (file names under shaders/; the stage follows
    //! the extension: .vert .frag .geom .comp). \throw GlError with "shaders/FILE:LINE: …".
    explicit Program(const std::vector<std::string>& files);
    //! \brief The same from an explicit source table (tests), with `defines` put after each
    //! stage's #version line (specialised variants of one shader).
    Program(const std::vector<std::string>& files,
            const std::map<std::string, std::string>& sources, const std::string& defines = "");
    ~Program();
    Program(Program&& o) noexcept;
    Program& operator=(Program&& o) noexcept;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    void use() const;
    unsigned id() const { return id_; }

    //! \brief Set a uniform of the program (ignored when the compiler removed it).
    void set(const char* name, int v);
    void set(const char* name, float v);
    void set(const char* name, const glm::vec2& v);
    void set(const char* name, const glm::ivec2& v);
    void set(const char* name, const glm::vec3& v);
    void set(const char* name, const glm::vec4& v);
    void set(const char* name, const glm::mat3& v);
    void set(const char* name, const glm::mat4& v);
    void set_array(const char* name, const std::vector<glm::vec4>& v);

  private:
    int location(const char* name);
    unsigned id_ = 0;
    std::unordered_map<std::string, int> locations_;
};

}  // namespace depict::gl
