#pragma once
//! \file Style documents (JSON). Every parameter has a default, a unit and a valid range; an
//! error names the file and the JSON path (`toon.ramp[1]: not a colour`). Unknown keys are
//! errors too, so a typo never silently falls back to a default.
//!
//! The common part (background, lights, antialiasing) is read here; each renderer reads its
//! own section (`toon`, later `xtoon`, `painterly`, …) with StyleReader.

#include <filesystem>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "depict/scene/light.h"

namespace depict::scene {

//! \brief Reads one JSON object, tracking its path for error messages.
class StyleReader {
  public:
    StyleReader(const nlohmann::json* j, std::string path, std::string file);

    bool has(const char* key) const;
    //! \brief The raw value of `key`, or nullptr when absent.
    const nlohmann::json* find(const char* key) const;
    //! \brief A number in [lo, hi]; `def` when absent.
    double number(const char* key, double def, double lo, double hi) const;
    int integer(const char* key, int def, int lo, int hi) const;
    bool boolean(const char* key, bool def) const;
    //! \brief One of `allowed`; `def` when absent.
    std::string choice(const char* key, const std::string& def,
                       std::initializer_list<const char*> allowed) const;
    std::string string(const char* key, const std::string& def) const;
    //! \brief A colour: "#rrggbb", "#rrggbbaa", "transparent", or [r, g, b(, a)] in sRGB 0–1.
    //! Returned in linear RGB with straight alpha.
    glm::vec4 color(const char* key, const glm::vec4& def) const;
    glm::vec4 color_at(const nlohmann::json& v, const std::string& path) const;
    glm::vec3 vec3(const char* key, const glm::vec3& def) const;
    //! \brief The sub-object `key` (an empty object when absent).
    StyleReader child(const char* key) const;
    //! \brief The array `key` (empty when absent). \throw InputError if it is not an array.
    const nlohmann::json& array(const char* key) const;
    //! \brief Fail on any key not in `allowed`.
    void only_keys(std::initializer_list<const char*> allowed) const;

    std::string path_of(const std::string& key) const;
    //! \brief This object's own JSON path ("" at the root).
    const std::string& path() const { return path_; }
    [[noreturn]] void fail(const std::string& path, const std::string& reason) const;
    const std::string& file() const { return file_; }
    //! \brief Resolve a path written in the document relative to the document's folder.
    std::filesystem::path resolve(const std::string& p) const;

  private:
    const nlohmann::json* j_;
    std::string path_, file_;
};

struct Style {
    std::string shading =
        "toon";  //!< the renderer: "toon", "lambert" or "xtoon" ("renderer" or "shading" key)
    glm::vec4 background{1.0f};          //!< linear RGB + alpha
    std::vector<Light> lights{Light{}};  //!< the first is the key light that toon shading uses
    int samples = 4;                     //!< MSAA samples (1, 2, 4, 8)
    nlohmann::json doc = nlohmann::json::object();  //!< the whole document, for the renderers
    std::string file;  //!< where it came from ("" for a built-in style)

    StyleReader reader() const { return StyleReader(&doc, "", file); }
};

//! \brief Parse a style document. \throw InputError with file, line (for syntax errors) and
//! JSON path (for bad values).
Style parse_style(const std::string& text, const std::string& file);
//! \brief Load a style: a built-in preset by name (data/styles/NAME.json, embedded at build
//! time: toon, lambert, warm, soft, ink, …) or a JSON file.
//! \throw InputError naming the presets when neither exists.
Style load_style(const std::string& name_or_file);

//! \brief The preset documents of data/styles/, by file name ("toon.json").
const std::map<std::string, std::string>& builtin_style_documents();
//! \brief Names of the presets ("toon", "lambert", …).
std::vector<std::string> builtin_style_names();

}  // namespace depict::scene
