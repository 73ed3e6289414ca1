// The style schema is the one description of every parameter: these tests hold the table to
// itself (paths, defaults inside ranges), to the readers (each range it states is the one the
// reader enforces, each default the one it uses) and to docs/style-reference.md.
#include "depict/scene/style_schema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/render/style_renderer.h"
#include "depict/scene/style.h"

namespace depict::scene {
namespace {
using nlohmann::json;

TEST(StyleSchema, EveryPathIsUniqueAndItsGroupComesFirst) {
    std::set<std::string> seen;
    for (const auto& s : style_schema()) {
        EXPECT_TRUE(seen.insert(s.path).second) << "twice: " << s.path;
        std::string parent = s.parent();
        if (parent.size() > 2 && parent.substr(parent.size() - 2) == "[]")
            parent.resize(parent.size() - 2);
        if (!parent.empty()) {
            EXPECT_TRUE(seen.count(parent)) << s.path << " before its group";
        }
        EXPECT_FALSE(s.doc.empty()) << s.path;
        EXPECT_EQ(find_param(s.path), &s) << s.path;
    }
}

TEST(StyleSchema, DefaultsLieInsideTheirRanges) {
    for (const auto& s : style_schema()) {
        if (s.def.is_null()) continue;
        if (s.type == ParamType::Number || s.type == ParamType::Integer) {
            ASSERT_TRUE(s.def.is_number()) << s.path;
            const double x = s.def.get<double>();
            EXPECT_TRUE(s.lo_open ? x > s.lo : x >= s.lo) << s.path;
            EXPECT_LE(x, s.hi) << s.path;
        }
        if (s.type == ParamType::Choice || s.type == ParamType::Tones ||
            (s.type == ParamType::File && !s.choices.empty() && s.choices[0][0] != '<')) {
            const auto& c = s.choices;
            EXPECT_NE(std::find(c.begin(), c.end(), s.def.get<std::string>()), c.end()) << s.path;
        }
    }
}

TEST(StyleSchema, GroupsThatAreLikeOthersTakeTheirKeys) {
    EXPECT_EQ(find_param("detail.r"), find_param(schema_path_of("layers[2].detail.r")));
    EXPECT_EQ(find_param("detail.r")->path, "layers[].detail.r");
    EXPECT_EQ(find_param("layers[].name")->path, "layers[].name");
    EXPECT_EQ(find_param("painterly.epsilon"), find_param("painterly.layers[].epsilon"));
    EXPECT_EQ(find_param("shape.local.map"), find_param("layers[].detail.map"));
    EXPECT_EQ(find_param("layers[].shape.local.max_pixels"), find_param("detail.max_pixels"));
    EXPECT_EQ(find_param("texture.operators[].amount"),
              find_param("toon_texture.operators[].amount"));
    EXPECT_EQ(find_param("toon_texture.operators[].ramps[].smooth"),
              find_param("toon_texture.base.smooth"));
    EXPECT_EQ(find_param("detail.nonsense"), nullptr);
    EXPECT_EQ(find_param("lights[].radius"), nullptr);
    // A layer lists the root's layer keys and its own name, not the root's renderer or lights.
    std::set<std::string> keys;
    for (const ParamSpec* p : params_in("layers[]")) keys.insert(p->key());
    EXPECT_TRUE(keys.count("name") && keys.count("detail") && keys.count("opacity"));
    EXPECT_TRUE(keys.count("renderer") == 0 && keys.count("lights") == 0 &&
                keys.count("layers") == 0)
        << "layers hold layer keys only";
}

// The renderers each key applies to, and a document that sets `path` to `value` there: every
// group on the way made, arrays as one element, the detail map one that takes the key.
json document_setting(const ParamSpec& s, const std::string& renderer, const json& value) {
    json doc = {{"renderer", renderer}};
    json* at = &doc;
    std::string path = s.path;
    std::size_t from = 0;
    while (true) {
        const std::size_t dot = path.find('.', from);
        std::string key =
            path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
        const bool list = key.size() > 2 && key.substr(key.size() - 2) == "[]";
        if (list) key.resize(key.size() - 2);
        if (dot == std::string::npos) {
            (*at)[key] = value;
            break;
        }
        if (list) {
            (*at)[key] = json::array({json::object()});
            at = &(*at)[key][0];
        } else {
            if (!at->contains(key)) (*at)[key] = json::object();
            at = &(*at)[key];
        }
        from = dot + 1;
    }
    // Keys that need a sibling to mean anything.
    if (s.path == "toon.smooth") doc["toon"]["ramp"] = json::array({"#000000", "#ffffff"});
    if (s.path == "lights[].cone" || s.path == "lights[].cone_blend") {
        doc["lights"][0]["type"] = "spot";
        doc["lights"][0]["position"] = json::array({0, 0, 1});
    }
    return doc;
}

std::string error_reading(const json& doc) {
    try {
        render::check_style(parse_style(doc.dump(), "s.json"));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// Each number's range, as the schema states it, is the range its reader enforces: its bounds
// are accepted, just past them is an error that names the key's JSON path and the range.
TEST(StyleSchema, ReadersEnforceTheRangesItStates) {
    int checked = 0;
    for (const auto& s : style_schema()) {
        if ((s.type != ParamType::Number && s.type != ParamType::Integer) || s.def.is_null() ||
            !s.choices.empty() || s.path.rfind("toon_texture", 0) == 0 ||
            s.path.rfind("layers[].detail.", 0) == 0)
            continue;  // the detail map's keys depend on the map; toon textures have their own test
        std::string renderer;
        for (const auto& r : renderer_names())
            if (param_applies(s, r) && renderer.empty()) renderer = r;
        ASSERT_FALSE(renderer.empty()) << s.path;
        const std::string at = s.path.find("[]") == std::string::npos
                                   ? s.path
                                   : s.path.substr(0, s.path.find("[]")) + "[0]" +
                                         s.path.substr(s.path.find("[]") + 2);
        EXPECT_EQ(error_reading(document_setting(s, renderer, s.def)), "") << s.path;
        if (!s.lo_open && s.path != "pattern.lod.s1") {  // s1 must also exceed s0
            const json lo =
                s.type == ParamType::Integer ? json(static_cast<int>(s.lo)) : json(s.lo);
            EXPECT_EQ(error_reading(document_setting(s, renderer, lo)), "") << s.path;
        }
        const json over = s.type == ParamType::Integer ? json(static_cast<long long>(s.hi) + 1)
                                                       : json(s.hi + std::max(1.0, std::abs(s.hi)));
        const std::string e = error_reading(document_setting(s, renderer, over));
        EXPECT_NE(e.find(at + ": must be in"), std::string::npos) << s.path << ": " << e;
        ++checked;
    }
    EXPECT_GT(checked, 30);
}

TEST(StyleSchema, UnknownKeysListTheSchemasKeys) {
    const std::string e = error_reading(
        {{"renderer", "painterly"}, {"painterly", {{"layers", {{{"brsh", "round"}}}}}}});
    EXPECT_NE(e.find("painterly.layers[0].brsh: unknown key"), std::string::npos) << e;
    EXPECT_NE(e.find("brush"), std::string::npos) << e;
    EXPECT_NE(
        error_reading({{"renderer", "xtoon"}, {"shape", {{"local", {{"zmin", 1}, {"mapp", 1}}}}}})
            .find("shape.local.mapp: unknown key"),
        std::string::npos);
}

TEST(StyleSchema, EveryPresetReadsAndNamesItsRenderer) {
    for (const auto& name : builtin_style_names()) {
        const Style s = load_style(name);
        EXPECT_NO_THROW(render::check_style(s)) << name;
        EXPECT_NE(std::find(renderer_names().begin(), renderer_names().end(), s.shading),
                  renderer_names().end());
    }
}

TEST(StyleSchema, TheReferencePageIsWrittenFromIt) {
    const std::string page = read_file(std::string(DEPICT_SOURCE_DIR) + "/docs/style-reference.md");
    EXPECT_EQ(page, style_schema_markdown())
        << "docs/style-reference.md is out of date: run depict styles --markdown -o "
           "docs/style-reference.md";
    for (const auto& s : style_schema())
        EXPECT_NE(page.find("`" + s.path + "`"), std::string::npos) << s.path;
}

}  // namespace
}  // namespace depict::scene
