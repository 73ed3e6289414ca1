// SVG reader (drawing/svg.h): pugixml for the XML, svg_path.h for the geometry.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <sstream>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/drawing/svg.h"
#include "depict/drawing/svg_path.h"

namespace depict::drawing {
namespace {
using svg::Affine;

constexpr double kMaxCanvas = 1e6;      // canvas side, canvas units
constexpr double kMaxCoordinate = 1e7;  // any flattened coordinate
constexpr std::size_t kMaxSamples = 50'000'000;
constexpr int kMaxDepth = 256;  // element nesting, <use> included
constexpr double kPi = 3.14159265358979323846;

// CSS colour keywords (CSS Color Module Level 3, the 147 SVG names).
const char* const kNamedColors =
    "aliceblue:f0f8ff antiquewhite:faebd7 aqua:00ffff aquamarine:7fffd4 azure:f0ffff "
    "beige:f5f5dc bisque:ffe4c4 black:000000 blanchedalmond:ffebcd blue:0000ff "
    "blueviolet:8a2be2 brown:a52a2a burlywood:deb887 cadetblue:5f9ea0 chartreuse:7fff00 "
    "chocolate:d2691e coral:ff7f50 cornflowerblue:6495ed cornsilk:fff8dc crimson:dc143c "
    "cyan:00ffff darkblue:00008b darkcyan:008b8b darkgoldenrod:b8860b darkgray:a9a9a9 "
    "darkgreen:006400 darkgrey:a9a9a9 darkkhaki:bdb76b darkmagenta:8b008b "
    "darkolivegreen:556b2f darkorange:ff8c00 darkorchid:9932cc darkred:8b0000 "
    "darksalmon:e9967a darkseagreen:8fbc8f darkslateblue:483d8b darkslategray:2f4f4f "
    "darkslategrey:2f4f4f darkturquoise:00ced1 darkviolet:9400d3 deeppink:ff1493 "
    "deepskyblue:00bfff dimgray:696969 dimgrey:696969 dodgerblue:1e90ff firebrick:b22222 "
    "floralwhite:fffaf0 forestgreen:228b22 fuchsia:ff00ff gainsboro:dcdcdc ghostwhite:f8f8ff "
    "gold:ffd700 goldenrod:daa520 gray:808080 grey:808080 green:008000 greenyellow:adff2f "
    "honeydew:f0fff0 hotpink:ff69b4 indianred:cd5c5c indigo:4b0082 ivory:fffff0 "
    "khaki:f0e68c lavender:e6e6fa lavenderblush:fff0f5 lawngreen:7cfc00 "
    "lemonchiffon:fffacd lightblue:add8e6 lightcoral:f08080 lightcyan:e0ffff "
    "lightgoldenrodyellow:fafad2 lightgray:d3d3d3 lightgreen:90ee90 lightgrey:d3d3d3 "
    "lightpink:ffb6c1 lightsalmon:ffa07a lightseagreen:20b2aa lightskyblue:87cefa "
    "lightslategray:778899 lightslategrey:778899 lightsteelblue:b0c4de lightyellow:ffffe0 "
    "lime:00ff00 limegreen:32cd32 linen:faf0e6 magenta:ff00ff maroon:800000 "
    "mediumaquamarine:66cdaa mediumblue:0000cd mediumorchid:ba55d3 mediumpurple:9370db "
    "mediumseagreen:3cb371 mediumslateblue:7b68ee mediumspringgreen:00fa9a "
    "mediumturquoise:48d1cc mediumvioletred:c71585 midnightblue:191970 mintcream:f5fffa "
    "mistyrose:ffe4e1 moccasin:ffe4b5 navajowhite:ffdead navy:000080 oldlace:fdf5e6 "
    "olive:808000 olivedrab:6b8e23 orange:ffa500 orangered:ff4500 orchid:da70d6 "
    "palegoldenrod:eee8aa palegreen:98fb98 paleturquoise:afeeee palevioletred:db7093 "
    "papayawhip:ffefd5 peachpuff:ffdab9 peru:cd853f pink:ffc0cb plum:dda0dd "
    "powderblue:b0e0e6 purple:800080 red:ff0000 rosybrown:bc8f8f royalblue:4169e1 "
    "saddlebrown:8b4513 salmon:fa8072 sandybrown:f4a460 seagreen:2e8b57 seashell:fff5ee "
    "sienna:a0522d silver:c0c0c0 skyblue:87ceeb slateblue:6a5acd slategray:708090 "
    "slategrey:708090 snow:fffafa springgreen:00ff7f steelblue:4682b4 tan:d2b48c "
    "teal:008080 thistle:d8bfd8 tomato:ff6347 turquoise:40e0d0 violet:ee82ee wheat:f5deb3 "
    "white:ffffff whitesmoke:f5f5f5 yellow:ffff00 yellowgreen:9acd32";

const std::map<std::string, glm::dvec3>& named_colors() {
    static const std::map<std::string, glm::dvec3> table = [] {
        std::map<std::string, glm::dvec3> t;
        std::istringstream in(kNamedColors);
        std::string item;
        while (in >> item) {
            auto c = item.find(':');
            t[item.substr(0, c)] = color::parse_hex("#" + item.substr(c + 1));
        }
        return t;
    }();
    return table;
}

std::string trim(std::string_view s) {
    std::size_t a = s.find_first_not_of(" \t\r\n\f");
    if (a == std::string_view::npos) return {};
    std::size_t b = s.find_last_not_of(" \t\r\n\f");
    return std::string(s.substr(a, b - a + 1));
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Element and attribute names without a namespace prefix, except the ones we look up with it.
std::string local_name(const char* name) {
    std::string n(name);
    auto c = n.find(':');
    return c == std::string::npos ? n : n.substr(c + 1);
}

struct Paint {
    bool set = false;  // false: inherit
    bool none = true;
    bool current = false;  // currentColor
    glm::dvec3 srgb{0.0};
};

// The inherited part of the style, plus the accumulated group opacity.
struct Style {
    Paint stroke{true, true, false, {}};
    Paint fill{true, false, false, {}};  // SVG's initial fill is black
    double stroke_width = 1.0;           // user units of the element
    double stroke_opacity = 1.0, fill_opacity = 1.0, opacity = 1.0;
    glm::dvec3 color{0.0};
    bool visible = true;
};

struct Viewport {
    double width = 0, height = 0;
};

class Reader {
  public:
    Reader(std::string_view text, std::string name, const SvgReadOptions& o, SvgReport& r)
        : text_(text), name_(std::move(name)), opt_(o), report_(r) {
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') newlines_.push_back(i);
    }

    Drawing read() {
        if (!(opt_.tolerance > 0.0 && opt_.tolerance < 1e6))
            throw InputError(name_, 0, "flattening tolerance must be > 0");
        if (trim(text_).empty()) throw InputError(name_, 0, "empty file: not an SVG drawing");
        pugi::xml_parse_result res =
            doc_.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
        if (!res)
            throw InputError(name_, line_at(static_cast<std::size_t>(res.offset)),
                             fmt::format("malformed XML: {}", res.description()));
        pugi::xml_node root = doc_.document_element();
        if (local_name(root.name()) != "svg")
            throw InputError(name_, line_of(root),
                             fmt::format("root element is <{}>, not <svg>", root.name()));
        collect(root);
        Affine m;
        Viewport vp = root_viewport(root, m);
        drawing_.width = static_cast<float>(vp.width);
        drawing_.height = static_cast<float>(vp.height);
        bool displayed = true;
        Style style = element_style(root, Style{}, displayed, vp);
        if (displayed) walk_children(root, m * element_transform(root), style, "", vp, 0);
        report_.strokes = static_cast<int>(drawing_.strokes.size());
        for (std::size_t i = 0; i < drawing_.strokes.size(); ++i)
            drawing_.strokes[i].id = static_cast<int>(i);
        return std::move(drawing_);
    }

  private:
    int line_at(std::size_t offset) const {
        return static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) -
                                newlines_.begin()) +
               1;
    }
    int line_of(const pugi::xml_node& n) const {
        auto off = n.offset_debug();
        return off < 0 ? 0 : line_at(static_cast<std::size_t>(off));
    }
    [[noreturn]] void fail(const pugi::xml_node& n, const std::string& why) const {
        throw InputError(name_, line_of(n), fmt::format("<{}>: {}", n.name(), why));
    }

    // Index ids (for <use>) and gather <style> sheets.
    void collect(const pugi::xml_node& root) {
        std::vector<pugi::xml_node> stack{root};
        while (!stack.empty()) {
            pugi::xml_node n = stack.back();
            stack.pop_back();
            if (n.type() != pugi::node_element) continue;
            if (const char* id = n.attribute("id").value(); *id) ids_.emplace(id, n);
            if (local_name(n.name()) == "style") parse_css(n.child_value(), n);
            for (pugi::xml_node c = n.last_child(); c; c = c.previous_sibling()) stack.push_back(c);
        }
    }

    // Simple selectors only: tag, .class, #id, tag.class, and comma-separated lists of them.
    void parse_css(std::string css, const pugi::xml_node& at) {
        // Strip comments.
        for (std::size_t a; (a = css.find("/*")) != std::string::npos;) {
            std::size_t b = css.find("*/", a + 2);
            css.erase(a, b == std::string::npos ? std::string::npos : b + 2 - a);
        }
        std::size_t pos = 0;
        while (true) {
            std::size_t open = css.find('{', pos);
            if (open == std::string::npos) break;
            std::size_t close = css.find('}', open);
            if (close == std::string::npos) fail(at, "unterminated rule in <style>");
            std::string selectors = css.substr(pos, open - pos);
            std::string body = css.substr(open + 1, close - open - 1);
            std::stringstream ss(selectors);
            std::string sel;
            while (std::getline(ss, sel, ',')) {
                sel = trim(sel);
                if (sel.empty() || sel.find_first_of(" >+~:[*") != std::string::npos) continue;
                css_.push_back({sel, body});
            }
            pos = close + 1;
        }
    }

    bool css_matches(const std::string& sel, const pugi::xml_node& n) const {
        std::string tag, cls, id;
        std::size_t i = 0;
        auto read_ident = [&]() {
            std::size_t b = i;
            while (i < sel.size() && sel[i] != '.' && sel[i] != '#') ++i;
            return sel.substr(b, i - b);
        };
        if (i < sel.size() && sel[i] != '.' && sel[i] != '#') tag = read_ident();
        while (i < sel.size()) {
            char k = sel[i++];
            std::string v = read_ident();
            if (k == '.')
                cls = v;
            else
                id = v;
        }
        if (!tag.empty() && tag != local_name(n.name())) return false;
        if (!id.empty() && id != n.attribute("id").value()) return false;
        if (!cls.empty()) {
            std::stringstream cs(n.attribute("class").value());
            std::string c;
            bool found = false;
            while (cs >> c) found = found || c == cls;
            if (!found) return false;
        }
        return true;
    }

    double parse_length(const pugi::xml_node& n, const std::string& what, std::string v,
                        double percent_of) const {
        v = trim(v);
        std::size_t pos = 0;
        double x = 0.0;
        if (!svg::parse_number(v, pos, x))
            fail(n, fmt::format("{}: expected a length, got '{}'", what, v));
        std::string unit = lower(trim(std::string_view(v).substr(pos)));
        double scale = 1.0;
        if (unit.empty() || unit == "px")
            scale = 1.0;
        else if (unit == "pt")
            scale = 96.0 / 72.0;
        else if (unit == "pc")
            scale = 16.0;
        else if (unit == "mm")
            scale = 96.0 / 25.4;
        else if (unit == "cm")
            scale = 96.0 / 2.54;
        else if (unit == "in")
            scale = 96.0;
        else if (unit == "em")
            scale = 16.0;  // the CSS default font size
        else if (unit == "ex")
            scale = 8.0;
        else if (unit == "%")
            scale = percent_of / 100.0;
        else
            fail(n, fmt::format("{}: unknown unit '{}' in '{}'", what, unit, v));
        double r = x * scale;
        if (!std::isfinite(r) || std::abs(r) > kMaxCoordinate)
            fail(n, fmt::format("{}: absurd value '{}'", what, v));
        return r;
    }

    std::optional<glm::dvec3> parse_color(const pugi::xml_node& n, const std::string& prop,
                                          std::string v, const Style& st, Paint& paint) const {
        v = trim(v);
        std::string lv = lower(v);
        paint.set = true;
        paint.none = false;
        paint.current = false;
        if (lv == "none" || lv == "transparent") {
            paint.none = true;
            return std::nullopt;
        }
        if (lv == "currentcolor") {
            paint.current = true;
            return st.color;
        }
        if (lv.rfind("url(", 0) == 0) {
            // A paint server (gradient, pattern): its fallback colour, or black.
            auto close = lv.find(')');
            std::string fallback = close == std::string::npos ? "" : trim(lv.substr(close + 1));
            if (fallback == "none") {
                paint.none = true;
                return std::nullopt;
            }
            if (!fallback.empty()) return parse_color(n, prop, fallback, st, paint);
            return glm::dvec3(0.0);
        }
        if (!lv.empty() && lv[0] == '#') {
            std::string hex = lv.substr(1);
            if (hex.size() == 3) hex = {hex[0], hex[0], hex[1], hex[1], hex[2], hex[2]};
            if (hex.size() != 6 || hex.find_first_not_of("0123456789abcdef") != std::string::npos)
                fail(n, fmt::format("{}: bad colour '{}'", prop, v));
            return color::parse_hex("#" + hex);
        }
        if (lv.rfind("rgb(", 0) == 0 || lv.rfind("rgba(", 0) == 0) {
            auto open = lv.find('('), close = lv.find(')');
            if (close == std::string::npos) fail(n, fmt::format("{}: bad colour '{}'", prop, v));
            std::string args = lv.substr(open + 1, close - open - 1);
            std::replace(args.begin(), args.end(), ',', ' ');
            std::stringstream ss(args);
            glm::dvec3 c(0.0);
            for (int k = 0; k < 3; ++k) {
                std::string a;
                if (!(ss >> a)) fail(n, fmt::format("{}: bad colour '{}'", prop, v));
                std::size_t p = 0;
                double x = 0.0;
                if (!svg::parse_number(a, p, x))
                    fail(n, fmt::format("{}: bad colour '{}'", prop, v));
                c[k] = (p < a.size() && a[p] == '%') ? x / 100.0 : x / 255.0;
            }
            return glm::clamp(c, 0.0, 1.0);
        }
        auto it = named_colors().find(lv);
        if (it == named_colors().end()) fail(n, fmt::format("{}: unknown colour '{}'", prop, v));
        return it->second;
    }

    double parse_unit_interval(const pugi::xml_node& n, const std::string& prop,
                               const std::string& v) const {
        std::string t = trim(v);
        std::size_t p = 0;
        double x = 0.0;
        if (!svg::parse_number(t, p, x))
            fail(n, fmt::format("{}: expected a number, got '{}'", prop, v));
        if (p < t.size() && t[p] == '%') x /= 100.0;
        return std::clamp(x, 0.0, 1.0);
    }

    // Apply one property; `display` is returned through `displayed`.
    void apply_property(const pugi::xml_node& n, const std::string& prop, const std::string& value,
                        Style& st, bool& displayed, const Viewport& vp) const {
        std::string v = trim(value);
        if (auto imp = v.find("!important"); imp != std::string::npos) v = trim(v.substr(0, imp));
        if (v == "inherit" || v.empty()) return;
        if (prop == "stroke") {
            if (auto c = parse_color(n, prop, v, st, st.stroke)) st.stroke.srgb = *c;
        } else if (prop == "fill") {
            if (auto c = parse_color(n, prop, v, st, st.fill)) st.fill.srgb = *c;
        } else if (prop == "color") {
            Paint dummy;
            if (auto c = parse_color(n, prop, v, st, dummy)) st.color = *c;
            if (st.stroke.current) st.stroke.srgb = st.color;
            if (st.fill.current) st.fill.srgb = st.color;
        } else if (prop == "stroke-width") {
            double w = parse_length(n, prop, v, std::hypot(vp.width, vp.height) / std::sqrt(2.0));
            if (w < 0.0) fail(n, fmt::format("stroke-width must be ≥ 0, got '{}'", v));
            st.stroke_width = w;
        } else if (prop == "stroke-opacity") {
            st.stroke_opacity = parse_unit_interval(n, prop, v);
        } else if (prop == "fill-opacity") {
            st.fill_opacity = parse_unit_interval(n, prop, v);
        } else if (prop == "opacity") {
            st.opacity *= parse_unit_interval(n, prop, v);
        } else if (prop == "display") {
            if (lower(v) == "none") displayed = false;
        } else if (prop == "visibility") {
            std::string lv = lower(v);
            st.visible = !(lv == "hidden" || lv == "collapse");
        }
    }

    void apply_declarations(const pugi::xml_node& n, const std::string& body, Style& st,
                            bool& displayed, const Viewport& vp) const {
        std::stringstream ss(body);
        std::string decl;
        while (std::getline(ss, decl, ';')) {
            auto colon = decl.find(':');
            if (colon == std::string::npos) continue;
            apply_property(n, lower(trim(decl.substr(0, colon))), decl.substr(colon + 1), st,
                           displayed, vp);
        }
    }

    // The element's style: inherited, then presentation attributes, then <style> rules, then
    // its style attribute (CSS precedence, without specificity between rules).
    Style element_style(const pugi::xml_node& n, Style st, bool& displayed,
                        const Viewport& vp) const {
        static const char* const props[] = {"color",        "stroke",         "fill",
                                            "stroke-width", "stroke-opacity", "fill-opacity",
                                            "opacity",      "display",        "visibility"};
        // opacity is not inherited: the group's value multiplies in, then the element's.
        for (const char* p : props)
            if (pugi::xml_attribute a = n.attribute(p))
                apply_property(n, p, a.value(), st, displayed, vp);
        for (const auto& rule : css_)
            if (css_matches(rule.first, n)) apply_declarations(n, rule.second, st, displayed, vp);
        if (pugi::xml_attribute a = n.attribute("style"))
            apply_declarations(n, a.value(), st, displayed, vp);
        return st;
    }

    Viewport root_viewport(const pugi::xml_node& root, Affine& m) {
        Viewport vp;
        double vb[4] = {0, 0, 0, 0};
        bool have_vb = parse_viewbox(root, vb);
        auto length_attr = [&](const char* a, double& out) {
            std::string v = trim(root.attribute(a).value());
            if (v.empty() || v.back() == '%') return false;
            out = parse_length(root, a, v, 0.0);
            return true;
        };
        double w = 0, h = 0;
        bool have_w = length_attr("width", w), have_h = length_attr("height", h);
        if (have_vb) {
            vp.width = vb[2], vp.height = vb[3];
            m = Affine::translate(-vb[0], -vb[1]);
        } else {
            vp.width = have_w ? w : 300.0;  // SVG's default replaced-element size
            vp.height = have_h ? h : 150.0;
        }
        if (!(vp.width > 0.0 && vp.height > 0.0))
            fail(root, fmt::format("canvas size must be > 0, got {} x {}", vp.width, vp.height));
        if (vp.width > kMaxCanvas || vp.height > kMaxCanvas)
            fail(root, fmt::format("absurd canvas size {} x {}", vp.width, vp.height));
        return vp;
    }

    bool parse_viewbox(const pugi::xml_node& n, double (&vb)[4]) const {
        std::string v = n.attribute("viewBox").value();
        if (trim(v).empty()) return false;
        std::size_t pos = 0;
        for (int k = 0; k < 4; ++k) {
            while (pos < v.size() &&
                   (std::isspace(static_cast<unsigned char>(v[pos])) || v[pos] == ','))
                ++pos;
            if (!svg::parse_number(v, pos, vb[k]))
                fail(n, fmt::format("viewBox: expected 4 numbers, got '{}'", v));
        }
        if (!(vb[2] > 0.0 && vb[3] > 0.0))
            fail(n, fmt::format("viewBox: width and height must be > 0, got '{}'", v));
        for (double x : vb)
            if (std::abs(x) > kMaxCoordinate) fail(n, fmt::format("viewBox: absurd value '{}'", v));
        return true;
    }

    Affine element_transform(const pugi::xml_node& n) const {
        pugi::xml_attribute t = n.attribute("transform");
        if (!t) return {};
        try {
            return svg::parse_transform(t.value());
        } catch (const InputError& e) {
            fail(n, e.reason());
        }
    }

    double attr_length(const pugi::xml_node& n, const char* a, double percent_of,
                       double fallback = 0.0) const {
        pugi::xml_attribute at = n.attribute(a);
        if (!at || trim(at.value()).empty()) return fallback;
        return parse_length(n, a, at.value(), percent_of);
    }

    void walk_children(const pugi::xml_node& n, const Affine& m, const Style& st,
                       const std::string& category, const Viewport& vp, int depth) {
        for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
            if (c.type() == pugi::node_element) walk(c, m, st, category, vp, depth + 1);
    }

    void walk(const pugi::xml_node& n, const Affine& parent, const Style& parent_style,
              const std::string& category, const Viewport& vp, int depth) {
        if (depth > kMaxDepth) fail(n, "elements nested too deeply (or a <use> cycle)");
        const std::string tag = local_name(n.name());
        static const char* const skipped[] = {
            "defs",   "symbol", "clipPath",  "mask",     "marker",         "pattern",
            "style",  "title",  "desc",      "metadata", "linearGradient", "radialGradient",
            "filter", "script", "namedview", "font",     "font-face",      "cursor"};
        for (const char* s : skipped)
            if (tag == s) return;
        bool displayed = true;
        Style st = element_style(n, parent_style, displayed, vp);
        if (!displayed) {
            ++report_.invisible_skipped;
            return;
        }
        Affine m = parent * element_transform(n);
        if (tag == "g" || tag == "a" || tag == "switch") {
            std::string cat = category;
            if (std::string(n.attribute("inkscape:groupmode").value()) == "layer") {
                std::string label = n.attribute("inkscape:label").value();
                if (label.empty()) label = n.attribute("id").value();
                cat = cat.empty() ? label : cat + "/" + label;
            }
            walk_children(n, m, st, cat, vp, depth);
        } else if (tag == "svg") {
            // A nested viewport: x, y, and its viewBox fitted into width × height (xMidYMid meet).
            double x = attr_length(n, "x", vp.width), y = attr_length(n, "y", vp.height);
            double w = attr_length(n, "width", vp.width, vp.width);
            double h = attr_length(n, "height", vp.height, vp.height);
            Affine inner = m * Affine::translate(x, y);
            Viewport sub{w, h};
            double vb[4];
            if (parse_viewbox(n, vb)) {
                double s = std::min(w / vb[2], h / vb[3]);
                inner = inner * Affine::translate(0.5 * (w - s * vb[2]), 0.5 * (h - s * vb[3])) *
                        Affine::scale(s, s) * Affine::translate(-vb[0], -vb[1]);
                sub = {vb[2], vb[3]};
            }
            walk_children(n, inner, st, category, sub, depth);
        } else if (tag == "use") {
            std::string href = n.attribute("href").value();
            if (href.empty()) href = n.attribute("xlink:href").value();
            if (href.size() < 2 || href[0] != '#') return;
            auto it = ids_.find(href.substr(1));
            if (it == ids_.end()) {  // a dangling reference draws nothing (as in browsers)
                ++report_.invisible_skipped;
                return;
            }
            Affine um = m * Affine::translate(attr_length(n, "x", vp.width),
                                              attr_length(n, "y", vp.height));
            if (local_name(it->second.name()) == "symbol")
                walk_children(it->second, um, st, category, vp, depth);
            else
                walk(it->second, um, st, category, vp, depth + 1);
        } else if (tag == "text" || tag == "image" || tag == "foreignObject") {
            ++report_.unsupported_skipped;
        } else {
            std::vector<svg::Subpath> geometry = shape(n, tag, m, vp);
            if (!geometry.empty()) emit(n, geometry, st, m, category);
        }
    }

    std::vector<double> number_list(const pugi::xml_node& n, const char* a) const {
        std::string v = n.attribute(a).value();
        std::vector<double> out;
        std::size_t pos = 0;
        while (true) {
            while (pos < v.size() &&
                   (std::isspace(static_cast<unsigned char>(v[pos])) || v[pos] == ','))
                ++pos;
            if (pos >= v.size()) break;
            double x = 0.0;
            if (!svg::parse_number(v, pos, x))
                fail(n, fmt::format("{}: expected a number at character {}", a, pos + 1));
            out.push_back(x);
        }
        return out;
    }

    std::vector<svg::Subpath> shape(const pugi::xml_node& n, const std::string& tag,
                                    const Affine& m, const Viewport& vp) const {
        const double tol = opt_.tolerance;
        const double diag = std::hypot(vp.width, vp.height) / std::sqrt(2.0);
        std::vector<svg::Subpath> out;
        auto polygon = [&](const std::vector<glm::dvec2>& pts, bool closed) {
            svg::Subpath sp;
            for (auto p : pts) sp.points.push_back(m.apply(p));
            sp.closed = closed;
            if (sp.points.size() >= 2) out.push_back(std::move(sp));
        };
        try {
            if (tag == "path") {
                const char* d = n.attribute("data-centerline")
                                    ? n.attribute("data-centerline").value()
                                    : n.attribute("d").value();
                return svg::flatten_path(d, m, tol);
            }
            if (tag == "line") {
                polygon({{attr_length(n, "x1", vp.width), attr_length(n, "y1", vp.height)},
                         {attr_length(n, "x2", vp.width), attr_length(n, "y2", vp.height)}},
                        false);
            } else if (tag == "polyline" || tag == "polygon") {
                std::vector<double> v = number_list(n, "points");
                std::vector<glm::dvec2> pts;
                for (std::size_t i = 0; i + 1 < v.size(); i += 2) pts.push_back({v[i], v[i + 1]});
                polygon(pts, tag == "polygon");
            } else if (tag == "rect") {
                double x = attr_length(n, "x", vp.width), y = attr_length(n, "y", vp.height);
                double w = attr_length(n, "width", vp.width),
                       h = attr_length(n, "height", vp.height);
                if (w < 0 || h < 0) fail(n, "width and height must be ≥ 0");
                if (w == 0 || h == 0) return out;
                bool has_rx = !!n.attribute("rx"), has_ry = !!n.attribute("ry");
                double rx = attr_length(n, "rx", vp.width), ry = attr_length(n, "ry", vp.height);
                if (has_rx && !has_ry) ry = rx;
                if (has_ry && !has_rx) rx = ry;
                rx = std::clamp(rx, 0.0, w / 2), ry = std::clamp(ry, 0.0, h / 2);
                if (rx == 0.0 || ry == 0.0) {
                    polygon({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}, true);
                } else {
                    svg::Subpath sp;
                    sp.closed = true;
                    sp.points.push_back(m.apply({x + rx, y}));
                    auto corner = [&](double cx, double cy, double t0) {
                        svg::flatten_arc(sp.points, {cx, cy}, rx, ry, 0.0, t0, t0 + kPi / 2, m,
                                         tol);
                    };
                    sp.points.push_back(m.apply({x + w - rx, y}));
                    corner(x + w - rx, y + ry, -kPi / 2);
                    sp.points.push_back(m.apply({x + w, y + h - ry}));
                    corner(x + w - rx, y + h - ry, 0.0);
                    sp.points.push_back(m.apply({x + rx, y + h}));
                    corner(x + rx, y + h - ry, kPi / 2);
                    sp.points.push_back(m.apply({x, y + ry}));
                    corner(x + rx, y + ry, kPi);
                    sp.points.pop_back();  // the last corner ends on the first point
                    out.push_back(std::move(sp));
                }
            } else if (tag == "circle" || tag == "ellipse") {
                double cx = attr_length(n, "cx", vp.width), cy = attr_length(n, "cy", vp.height);
                double rx, ry;
                if (tag == "circle") {
                    rx = ry = attr_length(n, "r", diag);
                } else {
                    rx = attr_length(n, "rx", vp.width), ry = attr_length(n, "ry", vp.height);
                }
                if (rx < 0 || ry < 0) fail(n, "radius must be ≥ 0");
                if (rx == 0 || ry == 0) return out;
                svg::Subpath sp;
                sp.closed = true;
                sp.points.push_back(m.apply({cx + rx, cy}));
                svg::flatten_arc(sp.points, {cx, cy}, rx, ry, 0.0, 0.0, 2 * kPi, m, tol);
                sp.points.pop_back();
                out.push_back(std::move(sp));
            }
        } catch (const InputError& e) {
            if (!e.file().empty()) throw;
            fail(n, e.reason());
        }
        return out;
    }

    std::vector<float> float_list(const pugi::xml_node& n, const char* a) const {
        std::vector<float> out;
        for (double x : number_list(n, a)) out.push_back(static_cast<float>(x));
        return out;
    }

    void emit(const pugi::xml_node& n, std::vector<svg::Subpath>& geometry, const Style& st,
              const Affine& m, const std::string& category) {
        const bool centerline = !!n.attribute("data-centerline");
        const bool stroked = !st.stroke.none && st.stroke_width > 0.0;
        const bool filled = !st.fill.none;
        glm::dvec3 srgb;
        double alpha, width;
        if (centerline) {  // an outlined stroke written by depict: the fill is its colour
            srgb = st.fill.srgb, alpha = st.fill_opacity * st.opacity, width = 1.0;
        } else if (stroked && st.visible) {
            srgb = st.stroke.srgb, alpha = st.stroke_opacity * st.opacity;
            width = st.stroke_width * m.length_scale();
        } else if (filled && st.visible && opt_.fills == FillRule::Outline) {
            srgb = st.fill.srgb, alpha = st.fill_opacity * st.opacity, width = opt_.outline_width;
        } else {
            if (filled && st.visible)
                ++report_.fill_only_skipped;
            else
                ++report_.invisible_skipped;
            return;
        }
        glm::vec4 col(glm::vec3(color::srgb_to_linear(srgb)), static_cast<float>(alpha));
        Nature nature = Nature::User;
        std::string nat = n.attribute("data-nature").value();
        for (Nature k : {Nature::Silhouette, Nature::Crease, Nature::Border, Nature::Suggestive,
                         Nature::Hatching, Nature::User})
            if (nat == nature_name(k)) nature = k;
        const int cluster =
            n.attribute("data-cluster") ? n.attribute("data-cluster").as_int(-1) : -1;
        std::vector<float> widths, pressures;
        if (n.attribute("data-widths")) widths = float_list(n, "data-widths");
        if (n.attribute("data-pressures")) pressures = float_list(n, "data-pressures");
        // One value stands for every sample.
        if (widths.size() == 1) width = widths[0] * m.length_scale(), widths.clear();
        float pressure = 0.0f;
        if (pressures.size() == 1) pressure = pressures[0], pressures.clear();
        std::size_t offset = 0;  // per-sample data runs across the subpaths
        for (auto& sp : geometry) {
            Stroke s;
            s.category = category;
            s.nature = nature;
            s.cluster = cluster;
            s.closed = sp.closed;
            s.samples.resize(sp.points.size());
            for (std::size_t i = 0; i < sp.points.size(); ++i) {
                const glm::dvec2 p = sp.points[i];
                if (!(std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate))
                    fail(n, fmt::format("absurd coordinate ({}, {})", p.x, p.y));
                Sample& q = s.samples[i];
                q.position = glm::vec2(p);
                q.color = col;
                q.width = offset + i < widths.size()
                              ? widths[offset + i] * static_cast<float>(m.length_scale())
                              : static_cast<float>(width);
                q.pressure = offset + i < pressures.size() ? pressures[offset + i] : pressure;
            }
            offset += sp.points.size();
            samples_ += sp.points.size();
            if (samples_ > kMaxSamples)
                fail(n, fmt::format("more than {} samples: lower the precision (tolerance)",
                                    kMaxSamples));
            drawing_.strokes.push_back(std::move(s));
        }
    }

    std::string_view text_;
    std::string name_;
    const SvgReadOptions& opt_;
    SvgReport& report_;
    std::vector<std::size_t> newlines_;
    pugi::xml_document doc_;
    std::map<std::string, pugi::xml_node> ids_;
    std::vector<std::pair<std::string, std::string>> css_;
    Drawing drawing_;
    std::size_t samples_ = 0;
};

}  // namespace

Drawing parse_svg(std::string_view text, const std::string& name, const SvgReadOptions& options,
                  SvgReport* report) {
    SvgReport local;
    if (report) *report = SvgReport{};
    Reader r(text, name, options, report ? *report : local);
    return r.read();
}

Drawing read_svg(const std::filesystem::path& path, const SvgReadOptions& options,
                 SvgReport* report) {
    std::string text = read_file(path, std::uintmax_t{512} << 20);
    return parse_svg(text, path.string(), options, report);
}

}  // namespace depict::drawing
