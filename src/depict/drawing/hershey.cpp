#include "depict/drawing/hershey.h"

#include <algorithm>
#include <sstream>

#include "depict/core/error.h"
#include "depict/core/file.h"

namespace depict::drawing {

HersheyFont parse_jhf(const std::string& text, const std::string& name) {
    HersheyFont font;
    std::vector<std::string> lines;
    {
        std::istringstream in(text);
        std::string l;
        while (std::getline(in, l)) {
            if (!l.empty() && l.back() == '\r') l.pop_back();
            lines.push_back(l);
        }
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int line_no = static_cast<int>(i) + 1;
        std::string l = lines[i];
        if (l.find_first_not_of(' ') == std::string::npos) continue;
        if (l.size() < 8)
            throw InputError(name, line_no, "a glyph line needs its number and vertex count");
        HersheyGlyph g;
        int count = 0;
        try {
            g.number = std::stoi(l.substr(0, 5));
            count = std::stoi(l.substr(5, 3));
        } catch (const std::exception&) {
            throw InputError(name, line_no,
                             "expected the glyph number (columns 1-5) and vertex count (6-8)");
        }
        if (count < 1 || count > 1000) throw InputError(name, line_no, "vertex count out of range");
        std::string data = l.substr(8);
        // Long glyphs continue on the following lines.
        while (data.size() < static_cast<std::size_t>(2 * count) && i + 1 < lines.size())
            data += lines[++i];
        if (data.size() < static_cast<std::size_t>(2 * count))
            throw InputError(name, line_no,
                             "glyph " + std::to_string(g.number) + " has fewer than its " +
                                 std::to_string(count) + " vertices");
        auto coord = [&](char c) {
            if (c < ' ' || c > '~')
                throw InputError(name, line_no, "a coordinate character is not printable ASCII");
            return static_cast<int>(c) - 'R';
        };
        g.left = coord(data[0]);
        g.right = coord(data[1]);
        std::vector<glm::ivec2> cur;
        for (int k = 1; k < count; ++k) {
            char a = data[static_cast<std::size_t>(2 * k)],
                 b = data[static_cast<std::size_t>(2 * k + 1)];
            if (a == ' ' && b == 'R') {  // pen up
                if (!cur.empty()) g.strokes.push_back(std::move(cur));
                cur.clear();
                continue;
            }
            cur.emplace_back(coord(a), coord(b));
        }
        if (!cur.empty()) g.strokes.push_back(std::move(cur));
        font.glyphs.push_back(std::move(g));
    }
    if (font.glyphs.empty()) throw InputError(name, 0, "no glyphs: not a Hershey .jhf font");
    return font;
}

HersheyFont read_jhf(const std::filesystem::path& path) {
    return parse_jhf(read_file(path, std::uintmax_t{1} << 24), path.string());
}

Drawing layout_text(const HersheyFont& font, const std::string& text, float size,
                    float line_width) {
    Drawing d;
    const float s = size / 32.0f;
    const float line_height = 40.0f;  // Hershey ems are 32 units, lines 40 apart
    float x = 0.0f, max_x = 0.0f;
    int line = 0, id = 0;
    for (char ch : text) {
        if (ch == '\n') {
            max_x = std::max(max_x, x);
            x = 0.0f;
            ++line;
            continue;
        }
        int index = static_cast<unsigned char>(ch) - 32;
        if (index < 0 || index >= static_cast<int>(font.glyphs.size())) continue;
        const HersheyGlyph& g = font.glyphs[static_cast<std::size_t>(index)];
        const float base_y =
            20.0f + line_height * static_cast<float>(line);  // glyph origin: the centre line
        for (const auto& st : g.strokes) {
            Stroke stroke;
            stroke.id = id++;
            stroke.category = std::string(1, ch);
            for (const auto& v : st)
                stroke.samples.push_back({{s * (x + static_cast<float>(v.x - g.left)),
                                           s * (base_y + static_cast<float>(v.y))},
                                          line_width,
                                          0.0f,
                                          {0, 0, 0, 1}});
            d.strokes.push_back(std::move(stroke));
        }
        x += static_cast<float>(g.right - g.left);
    }
    max_x = std::max(max_x, x);
    d.width = std::max(1.0f, s * max_x);
    d.height = s * line_height * static_cast<float>(line + 1);
    for (auto& st : d.strokes) st.category.clear();  // one layer; the glyph is not a category
    return d;
}

}  // namespace depict::drawing
