#include "depict/drawing/scap.h"

#include <cmath>
#include <sstream>

#include "depict/core/error.h"
#include "depict/core/file.h"

namespace depict::drawing {

Drawing parse_scap(const std::string& text, const std::string& name) {
    Drawing d;
    std::istringstream in(text);
    std::string line;
    int line_no = 0;
    float default_width = 1.0f, stroke_width = 1.0f;
    bool have_canvas = false, in_stroke = false, have_id = false;
    Stroke cur;
    auto fail = [&](const std::string& why) { throw InputError(name, line_no, why); };
    auto finite = [](float v) { return std::isfinite(v) && std::abs(v) < 1e7f; };
    while (std::getline(in, line)) {
        ++line_no;
        std::size_t a = line.find_first_not_of(" \t\r");
        if (a == std::string::npos) continue;
        std::string s = line.substr(a);
        std::istringstream ls(s.substr(s[0] == '#' || s[0] == '@' ? 1 : 0));
        if (s[0] == '#') {
            if (!in_stroke && !have_canvas) {
                if (!(ls >> d.width >> d.height) || !finite(d.width) || !finite(d.height) ||
                    d.width <= 0 || d.height <= 0)
                    fail("expected the canvas size '#W H' with W, H > 0");
                have_canvas = true;
            } else if (in_stroke && !have_id) {
                if (!(ls >> cur.id >> cur.cluster)) fail("expected '#STROKE_ID CLUSTER_ID'");
                have_id = true;
            } else if (s.find("-->") != std::string::npos) {
                // Split records after the strokes: "#S [b, e) --> #R".
                StrokeSplit sp;
                char open = 0, comma = 0, close = 0, hash = 0;
                std::string arrow;
                if (!(ls >> sp.source >> open >> sp.begin >> comma >> sp.end >> close >> arrow >>
                      hash >> sp.result) ||
                    open != '[' || comma != ',' || close != ')' || arrow != "-->" || hash != '#')
                    fail("malformed split record, expected '#S [b, e) --> #R'");
                d.splits.push_back(sp);
            }
            // Any other '#' line is a comment (the real sketches comment out samples this way).
        } else if (s[0] == '@') {
            float t = 0;
            if (!(ls >> t) || !finite(t) || t < 0) fail("expected a thickness '@T' with T >= 0");
            if (in_stroke) {  // this stroke's thickness, for its samples before and after
                stroke_width = t;
                for (auto& p : cur.samples) p.width = t;
            } else {
                default_width = t;
            }
        } else if (s[0] == '{') {
            if (!have_canvas) fail("a stroke before the canvas size '#W H'");
            if (in_stroke) fail("'{' inside a stroke");
            in_stroke = true;
            have_id = false;
            cur = Stroke{};
            stroke_width = default_width;
        } else if (s[0] == '}') {
            if (!in_stroke) fail("'}' without '{'");
            in_stroke = false;
            if (!cur.samples.empty()) d.strokes.push_back(std::move(cur));
        } else {
            if (!in_stroke) fail("a sample outside a stroke");
            std::istringstream ps(s);
            Sample p;
            if (!(ps >> p.position.x >> p.position.y)) fail("expected a sample 'x y [pressure]'");
            if (!(ps >> p.pressure)) p.pressure = 0.0f;
            if (!finite(p.position.x) || !finite(p.position.y) || !finite(p.pressure))
                fail("non-finite or absurd coordinate");
            p.width = stroke_width;
            cur.samples.push_back(p);
        }
    }
    if (in_stroke) fail("the file ends inside a stroke (missing '}')");
    if (!have_canvas)
        throw InputError(name, 0, "empty or not a .scap file (no '#W H' canvas size)");
    return d;
}

Drawing read_scap(const std::filesystem::path& path) {
    return parse_scap(read_file(path, std::uintmax_t{1} << 28), path.string());
}

}  // namespace depict::drawing
