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
#include "depict/scene/style_schema.h"

namespace depict::scene {

//! \brief Reads one JSON object, tracking its path for error messages. Its values are read by
//! key; the type, range and default of each key come from the style schema (style_schema.h),
//! found from the reader's schema path (its JSON path with indices as `[]`). Asking for a key
//! the schema does not describe is a bug in depict (DEPICT_CHECK).
class StyleReader {
  public:
    StyleReader(const nlohmann::json* j, std::string path, std::string file);
    //! \brief A reader whose schema path is `schema` (a toon texture file: "toon_texture").
    StyleReader(const nlohmann::json* j, std::string path, std::string file, std::string schema);

    bool has(const char* key) const;
    //! \brief The raw value of `key`, or nullptr when absent.
    const nlohmann::json* find(const char* key) const;
    //! \brief A number in the schema's range; the schema's default (or `def`) when absent.
    double number(const char* key) const;
    double number(const char* key, double def) const;
    int integer(const char* key) const;
    int integer(const char* key, int def) const;
    bool boolean(const char* key) const;
    //! \brief One of the schema's choices; its default when absent (none: the key is required).
    std::string choice(const char* key) const;
    std::string string(const char* key, const std::string& def) const;
    //! \brief A colour: "#rrggbb", "#rrggbbaa", "transparent", or [r, g, b(, a)] in sRGB 0–1.
    //! Returned in linear RGB with straight alpha; the schema's default (or `def`) when absent.
    glm::vec4 color(const char* key) const;
    glm::vec4 color(const char* key, const glm::vec4& def) const;
    glm::vec4 color_at(const nlohmann::json& v, const std::string& path) const;
    glm::vec3 vec3(const char* key, const glm::vec3& def) const;
    //! \brief The sub-object `key` (an empty object when absent).
    StyleReader child(const char* key) const;
    //! \brief Element i of the array `key` (which must exist); fails unless it is an object.
    StyleReader element(const char* key, std::size_t i) const;
    //! \brief The array `key` (empty when absent). \throw InputError if it is not an array.
    const nlohmann::json& array(const char* key) const;
    //! \brief Readers of the 1 to `most` elements of the array `key` ("layers" of a list
    //! group), each checked against the schema's keys. \throw InputError when it is not an
    //! array, is empty or is longer.
    std::vector<StyleReader> elements(const char* key, std::size_t most) const;
    //! \brief Fail on any key the schema does not list in this group.
    void only_schema_keys() const;
    //! \brief Fail on any key not in `allowed` (a subset of the schema's, for this case).
    void only_keys(std::initializer_list<const char*> allowed) const;
    //! \brief The schema's description of `key` here. \throw InternalError when it has none.
    const ParamSpec& spec(const char* key) const;

    std::string path_of(const std::string& key) const;
    //! \brief This object's own JSON path ("" at the root).
    const std::string& path() const { return path_; }
    //! \brief This object's schema path ("painterly.layers[]").
    const std::string& schema() const { return schema_; }
    [[noreturn]] void fail(const std::string& path, const std::string& reason) const;
    const std::string& file() const { return file_; }
    //! \brief Resolve a path written in the document relative to the document's folder.
    std::filesystem::path resolve(const std::string& p) const;

  private:
    const nlohmann::json* j_;
    std::string path_, file_, schema_;
};

//! \brief Where a style's surface colour comes from (the "color" key): its own colours, the
//! mesh file's materials shaded by its tones (a toon ramp's or X-Toon texture's luminance over
//! its lightest colour, Lambert's light), or its colours tinted by the materials. Files without
//! materials render as white materials. Also shaders' MATERIAL_COLOR (common/material.glsl).
enum class ColorSource { Style = 0, Material = 1, Tint = 2 };

//! \brief "style", "material", "tint" → ColorSource. \throw InputError naming the choices.
ColorSource color_source_named(const std::string& name, const std::string& where);

struct Style {
    std::string shading =
        "toon";  //!< the renderer: "toon", "lambert" or "xtoon" ("renderer" or "shading" key)
    glm::vec4 background{1.0f};              //!< linear RGB + alpha
    std::vector<Light> lights{Light{}};      //!< the first is the key light that toon shading uses
    int samples = 4;                         //!< MSAA samples (1, 2, 4, 8)
    ColorSource color = ColorSource::Style;  //!< the "color" key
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

//! \brief `s` with its lights turned by `deg` degrees about the up axis (the camera's for
//! camera-space lights, the world's for world-space ones): `depict render --light-orbit`.
Style lights_turned(Style s, float deg);

//! \brief The preset documents of data/styles/, by file name ("toon.json").
const std::map<std::string, std::string>& builtin_style_documents();
//! \brief Names of the presets ("toon", "lambert", …).
std::vector<std::string> builtin_style_names();

}  // namespace depict::scene
