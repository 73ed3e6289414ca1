#pragma once
//! \file The one description of every style parameter: its JSON path, type, range, default,
//! the renderers that read it and a line of documentation. The style readers (StyleReader's
//! schema-driven calls) take their ranges and defaults from here, so their error messages quote
//! it; the studio builds its style panel from it; `depict styles --markdown` writes
//! docs/style-reference.md from it (a test keeps that page in step).
//!
//! Paths are JSON paths with `[]` for "any element": `painterly.layers[].jitter.size`. A group
//! (Object or List) may be *like* another prefix: its keys are those of that prefix
//! (`layers[].shape.local` takes those of `layers[].detail`; the single painterly layer written
//! directly in `painterly` those of `painterly.layers[]`). The document root is like
//! `layers[]`: one X-Toon layer's keys may stand at the root.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace depict::scene {

enum class ParamType {
    Number,        //!< a number in [lo, hi] (lo excluded when lo_open); or false when or_false
    Integer,       //!< an integer in [lo, hi]
    Boolean,       //!< true or false
    Choice,        //!< one of `choices`
    Text,          //!< free text (names, descriptions)
    Color,         //!< "#rrggbb", "#rrggbbaa", "transparent" or [r, g, b(, a)] in sRGB 0–1
    Vec2,          //!< [x, y] (each in [lo, hi])
    Vec3,          //!< [x, y, z], finite
    File,          //!< a file relative to the style's folder, or one of `choices` (built-ins)
    ColorList,     //!< 1 to hi colours
    NumberList,    //!< increasing numbers in (lo, hi)
    NumberOrPair,  //!< a number in [lo, hi] or [at dark tones, at light tones]
    Tones,         //!< one of `choices` or [lo, hi] in [0, 1]
    Flags,         //!< a comma-separated list of `choices`
    Object,        //!< a group of parameters
    List,          //!< an array of groups (at most hi)
};

struct ParamSpec {
    std::string path;  //!< "painterly.layers[].epsilon"
    ParamType type = ParamType::Number;
    double lo = 0.0, hi = 0.0;
    bool lo_open = false;   //!< Number: lo itself is not allowed
    bool or_false = false;  //!< Number: `false` turns the feature off
    nlohmann::json def;     //!< the default; null when it depends on the scene (see doc) or none
    std::vector<std::string> choices;
    std::string like;  //!< Object/List/File: whose keys this group (a list: its items) takes
    std::string
        renderers;    //!< space-separated renderers that read it ("" any; groups' children inherit)
    std::string doc;  //!< one line
    //! \brief The key (last component, without "[]").
    std::string key() const;
    //! \brief The group's path ("" for the root).
    std::string parent() const;
};

//! \brief Every parameter, groups before their members, in documentation order.
const std::vector<ParamSpec>& style_schema();

//! \brief "layers[2].detail.r" → "layers[].detail.r".
std::string schema_path_of(const std::string& json_path);
//! \brief The spec at a schema path, following groups' `like` prefixes; nullptr when none.
const ParamSpec* find_param(const std::string& schema_path);
//! \brief The specs whose parent is `group` (following `like`), in schema order.
std::vector<const ParamSpec*> params_in(const std::string& group);
//! \brief Whether `spec` (or the group it belongs to) is read by `renderer`.
bool param_applies(const ParamSpec& spec, const std::string& renderer);
//! \brief The renderer names ("toon", "lambert", …), in documentation order.
const std::vector<std::string>& renderer_names();
//! \brief Range / values of a spec as the docs and error messages write them ("[0, 1]").
std::string describe_range(const ParamSpec& spec);
//! \brief docs/style-reference.md: one table per group.
std::string style_schema_markdown();
//! \brief The schema as JSON (for tools): an array of {path, type, range, default, …}.
nlohmann::json style_schema_json();
const char* to_string(ParamType t);

}  // namespace depict::scene
