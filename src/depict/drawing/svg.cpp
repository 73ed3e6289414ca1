#include "depict/drawing/svg.h"

#include <fmt/format.h>

#include <map>

#include "depict/color/spaces.h"

namespace depict::drawing {
namespace {
std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&')
            o += "&amp;";
        else if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '"')
            o += "&quot;";
        else
            o += c;
    }
    return o;
}
}  // namespace

std::string write_svg(const Drawing& d) {
    std::string out = fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" "
        "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" "
        "width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n",
        d.width, d.height);
    // Categories become layers, in order of first appearance; strokes keep their order inside.
    std::vector<std::string> order;
    std::map<std::string, std::vector<const Stroke*>> groups;
    for (const auto& s : d.strokes) {
        if (!groups.count(s.category)) order.push_back(s.category);
        groups[s.category].push_back(&s);
    }
    for (const auto& cat : order) {
        const bool layer = !cat.empty();
        if (layer)
            out += fmt::format(
                "  <g inkscape:groupmode=\"layer\" inkscape:label=\"{0}\" id=\"{0}\">\n",
                escape(cat));
        for (const Stroke* s : groups[cat]) {
            if (s->samples.empty()) continue;
            float w = 0.0f;
            for (const auto& p : s->samples) w += p.width;
            w /= static_cast<float>(s->samples.size());
            const glm::vec4 col = s->samples[0].color;
            std::string path =
                fmt::format("M{} {}", s->samples[0].position.x, s->samples[0].position.y);
            for (std::size_t i = 1; i < s->samples.size(); ++i)
                path += fmt::format(" L{} {}", s->samples[i].position.x, s->samples[i].position.y);
            if (s->closed) path += " Z";
            out += fmt::format(
                "{}  <path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-opacity=\"{}\" "
                "stroke-width=\"{}\" "
                "stroke-linecap=\"round\" stroke-linejoin=\"round\" data-nature=\"{}\"{}/>\n",
                layer ? "  " : "", path, color::to_hex(color::linear_to_srgb(color::dvec3(col))),
                col.a, w, nature_name(s->nature),
                s->cluster >= 0 ? fmt::format(" data-cluster=\"{}\"", s->cluster) : "");
        }
        if (layer) out += "  </g>\n";
    }
    out += "</svg>\n";
    return out;
}

}  // namespace depict::drawing
