#include "script.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "depict/core/error.h"

namespace depict::studio {
namespace {

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool is_count(const std::string& s, long lo, long hi) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    return !s.empty() && *end == '\0' && v >= lo && v <= hi;
}

Command parse_line(const std::string& raw, const std::string& source, int line) {
    Command c;
    c.source = source;
    c.line = line;
    const std::string text = trim(raw);
    std::istringstream in(text);
    in >> c.name;
    auto fail = [&](const std::string& why) -> Command {
        throw InputError(source, line, "'" + text + "': " + why);
    };
    if (c.name == "set") {
        std::string path;
        in >> path;
        std::string value;
        std::getline(in, value);
        value = trim(value);
        if (path.empty() || value.empty()) return fail("expected set PATH VALUE");
        c.args = {path, value};
        return c;
    }
    for (std::string a; in >> a;) c.args.push_back(a);
    // name → (fewest, most) arguments
    static const std::map<std::string, std::pair<std::size_t, std::size_t>> arity = {
        {"unset", {1, 1}},
        {"renderer", {1, 1}},
        {"load-style", {1, 1}},
        {"edit-style", {1, 1}},
        {"save-style", {1, 1}},
        {"camera", {1, 16}},
        {"light", {1, 1}},
        {"frame", {1, 1}},
        {"play", {0, 0}},
        {"pause", {0, 0}},
        {"step", {0, 1}},
        {"wait-frames", {1, 1}},
        {"wait-reload", {0, 1}},
        {"screenshot", {1, 2}},
        {"record", {2, 2}},
        {"report", {1, 1}},
        {"bench", {2, 2}},
        {"show", {2, 2}},
        {"load", {1, 1}},
        {"epsilon", {1, 1}},
        {"option", {2, 2}},
        {"lod", {1, 1}},
        {"level", {1, 1}},
        {"stroke", {2, 100000}},
        {"undo", {0, 0}},
        {"redo", {0, 0}},
        {"color-by", {1, 1}},
        {"view", {1, 1}},
        {"save", {1, 1}},
        {"save-drawing", {1, 1}},
        {"save-report", {1, 1}},
        {"send-lines", {0, 1}},
        {"mode", {1, 1}},
        {"quit", {0, 0}},
        {"picture", {1, 1}},
        {"palette", {2, 2}},
        {"edit", {3, 3}},
        {"transfer", {1, 1}},
        {"palette-view", {1, 1}},
        {"save-palette", {1, 1}},
        {"save-target", {1, 1}},
        {"save-recolored", {1, 1}},
        {"save-swatch", {1, 1}},
        {"save-segmentation", {1, 1}},
        {"save-scatter", {1, 1}},
        {"reference", {1, 1}},
        {"ref-stroke", {2, 100000}},
        {"pattern", {2, 2}},
        {"region", {3, 100000}},
        {"path", {2, 100000}},
        {"rect", {1, 1}},
        {"clear-target", {0, 0}},
        {"save-pattern", {1, 1}},
        {"save-analysis", {1, 1}},
        {"save-pattern-report", {1, 1}},
        {"save-reference", {1, 1}}};
    auto it = arity.find(c.name);
    if (it == arity.end())
        return fail(
            "unknown command (set, unset, renderer, load-style, edit-style, save-style, camera, "
            "light, frame, "
            "play, pause, step, wait-frames, wait-reload, screenshot, record, report, "
            "bench, show, quit; the canvas: load, epsilon, option, lod, level, stroke, undo, "
            "redo, color-by, view, save, save-drawing, save-report, send-lines, mode; the "
            "palette tool: picture, palette, edit, transfer, palette-view, save-palette, "
            "save-target, save-recolored, save-swatch, save-segmentation, save-scatter; the "
            "pattern tool: reference, ref-stroke, pattern, region, path, rect, clear-target, "
            "save-pattern, save-analysis, save-pattern-report, save-reference)");
    if (c.args.size() < it->second.first || c.args.size() > it->second.second)
        return fail("wrong number of arguments");
    if (c.name == "frame" && !is_count(c.args[0], 0, 100000))
        return fail("N must be a frame number");
    if ((c.name == "wait-frames" || c.name == "step") && !c.args.empty() &&
        !is_count(c.args[0], 1, 100000))
        return fail("N must be in [1, 100000]");
    if (c.name == "wait-reload" && !c.args.empty() && !is_count(c.args[0], 1, 600000))
        return fail("MS must be in [1, 600000]");
    if (c.name == "show") {
        static const std::vector<std::string> parts = {"ui",       "style",   "camera",
                                                       "timeline", "figures", "capture"};
        if (std::find(parts.begin(), parts.end(), c.args[0]) == parts.end() ||
            (c.args[1] != "on" && c.args[1] != "off"))
            return fail("expected show ui|style|camera|timeline|figures|capture on|off");
    }
    auto one_of = [&](std::initializer_list<const char*> values) {
        for (const char* v : values)
            if (c.args[0] == v) return true;
        return false;
    };
    if (c.name == "color-by" && !one_of({"cluster", "category", "nature", "none"}))
        return fail("expected color-by cluster|category|nature|none");
    if (c.name == "view" && !one_of({"side", "overlay", "input", "result"}))
        return fail("expected view side|overlay|input|result");
    if (c.name == "mode" && !one_of({"3d", "canvas", "palette", "pattern"}))
        return fail("expected mode 3d|canvas|palette|pattern");
    if (c.name == "palette-view" &&
        !one_of({"side", "picture", "recolored", "swatch", "segmentation", "scatter"}))
        return fail("expected palette-view side|picture|recolored|swatch|segmentation|scatter");
    if (c.name == "bench" && !is_count(c.args[0], 1, 100000))
        return fail("N must be in [1, 100000]");
    if ((c.name == "record" && !is_count(c.args[1], 1, 100000)))
        return fail("N must be in [1, 100000]");
    if (c.name == "screenshot" && c.args.size() == 2 && c.args[1] != "ui")
        return fail("expected screenshot F.png [ui]");
    if (c.name == "light") {
        float v[3];
        char tail = 0;
        if (std::sscanf(c.args[0].c_str(), "%f,%f,%f%c", &v[0], &v[1], &v[2], &tail) != 3 ||
            !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
            return fail("expected light X,Y,Z");
    }
    return c;
}

}  // namespace

std::vector<glm::vec2> parse_points(const Command& c) {
    std::vector<glm::vec2> pts;
    for (const auto& a : c.args) {
        float x = 0, y = 0;
        char tail = 0;
        if (std::sscanf(a.c_str(), "%f,%f%c", &x, &y, &tail) != 2 || !std::isfinite(x) ||
            !std::isfinite(y))
            throw InputError(c.source, c.line, "'" + a + "': a point is X,Y");
        pts.emplace_back(x, y);
    }
    return pts;
}

std::vector<Command> parse_script(const std::string& text, const std::string& source) {
    std::vector<Command> out;
    std::istringstream in(text);
    std::string raw;
    int line = 0;
    while (std::getline(in, raw)) {
        ++line;
        const std::string t = trim(raw);
        if (t.empty() || t[0] == '#') continue;
        out.push_back(parse_line(t, source, line));
    }
    return out;
}

std::vector<Command> parse_exec(const std::string& text) {
    std::vector<Command> out;
    std::size_t from = 0;
    int n = 0;
    while (from <= text.size()) {
        const auto semi = std::min(text.find(';', from), text.size());
        const std::string t = trim(text.substr(from, semi - from));
        ++n;
        if (!t.empty()) out.push_back(parse_line(t, "--exec", n));
        from = semi + 1;
    }
    return out;
}

}  // namespace depict::studio
