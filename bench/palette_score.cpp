// palette_score IMAGE HEX…: the mean CIEDE2000 from every visible pixel of IMAGE to the nearest
// of the given sRGB colours — how well a palette describes a picture, whoever made it (used by
// palette_quality.sh to compare depict with colorthief and node-vibrant).
#include <cstdio>
#include <string>
#include <vector>

#include "depict/color/difference.h"
#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/parallel.h"
#include "depict/image/io.h"

int main(int argc, char** argv) {
    using namespace depict;
    if (argc < 3) {
        std::fprintf(stderr, "usage: palette_score IMAGE #rrggbb...\n");
        return 2;
    }
    try {
        const image::Image img = image::read_image(argv[1]);
        std::vector<color::dvec3> pal;
        for (int i = 2; i < argc; ++i) pal.push_back(color::srgb_to_lab(color::parse_hex(argv[i])));
        std::vector<double> row(static_cast<std::size_t>(img.height()), 0.0);
        std::vector<long long> cnt(static_cast<std::size_t>(img.height()), 0);
        parallel_for(0, static_cast<std::size_t>(img.height()), [&](std::size_t y) {
            for (int x = 0; x < img.width(); ++x) {
                const glm::vec4 p = img.at(x, static_cast<int>(y));
                if (p.a < 0.5f) continue;
                const color::dvec3 lab = color::convert(glm::dvec3(p.r, p.g, p.b),
                                                        color::Space::Linear, color::Space::Lab);
                double best = 1e300;
                for (const auto& q : pal) best = std::min(best, color::delta_e2000(lab, q));
                row[y] += best;
                ++cnt[y];
            }
        });
        double s = 0;
        long long n = 0;
        for (std::size_t y = 0; y < row.size(); ++y) {
            s += row[y];
            n += cnt[y];
        }
        std::printf("%.3f\n", n > 0 ? s / static_cast<double>(n) : 0.0);
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "palette_score: %s\n", e.what());
        return 2;
    }
}
