// Determinism across threads: the same command gives the same bytes with one worker thread and
// with all of them (--threads 1 against --threads 0), for every verb whose work is parallel —
// palette, simplify, analyze and synth, painterly and the dynamic patterns.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "depict/core/rng.h"
#include "depict/image/image.h"
#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;

// Runs `args` (its output files named with {T}) once per thread setting and compares every
// output file's bytes.
void expect_same_bytes(const test::TempDir& dir, const std::vector<std::string>& args,
                       const std::vector<std::string>& outputs) {
    std::vector<std::string> first;
    for (const char* threads : {"1", "0"}) {
        std::vector<std::string> a;
        for (const auto& s : args) {
            std::string v = s;
            if (auto at = v.find("{T}"); at != std::string::npos) v.replace(at, 3, threads);
            a.push_back(v);
        }
        a.insert(a.end(), {"--threads", threads, "-q"});
        const auto r = test::run_cli(a);
        ASSERT_EQ(r.code, 0) << args[0] << " --threads " << threads << ": " << r.err;
        for (std::size_t k = 0; k < outputs.size(); ++k) {
            std::string name = outputs[k];
            name.replace(name.find("{T}"), 3, threads);
            const std::string bytes = test::read_text(dir / name);
            ASSERT_FALSE(bytes.empty()) << name;
            if (first.size() <= k)
                first.push_back(bytes);
            else
                EXPECT_EQ(bytes, first[k]) << args[0] << ": " << name << " differs by thread count";
        }
    }
}

TEST(Threads, PaletteIsTheSameOnOneThreadAndOnAll) {
    // A noisy picture of four colours, large enough that the mean shift splits its work.
    test::TempDir dir;
    image::Image img(256, 192);
    Rng rng(5);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const glm::vec3 base = x < 128 ? (y < 96 ? glm::vec3(0.6f, 0.1f, 0.1f)
                                                     : glm::vec3(0.1f, 0.4f, 0.1f))
                                           : (y < 96 ? glm::vec3(0.1f, 0.1f, 0.6f)
                                                     : glm::vec3(0.7f, 0.6f, 0.2f));
            const float n = static_cast<float>(rng.uniform(-0.05, 0.05));
            img.at(x, y) = glm::vec4(glm::clamp(base + n, 0.0f, 1.0f), 1.0f);
        }
    image::write_png(dir / "in.png", img);
    expect_same_bytes(dir,
                      {"palette", (dir / "in.png").string(), "-o", (dir / "p{T}.json").string(),
                       "--swatch", (dir / "s{T}.png").string(), "--segmentation",
                       (dir / "g{T}.png").string()},
                      {"p{T}.json", "s{T}.png", "g{T}.png"});
}

TEST(Threads, SimplifyAnalyzeAndSynthAreTheSameOnOneThreadAndOnAll) {
    test::TempDir dir;
    // 400 over-drawn wavy strokes in 80 bundles.
    std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' width='800' height='800' viewBox='0 0 800 800'>";
    Rng rng(9);
    for (int b = 0; b < 80; ++b) {
        const float x0 = static_cast<float>(rng.uniform(20, 600)),
                    y0 = static_cast<float>(rng.uniform(20, 780));
        for (int k = 0; k < 5; ++k) {
            std::string d;
            for (int i = 0; i <= 20; ++i) {
                const float x = x0 + 8.0f * i + static_cast<float>(rng.uniform(-1, 1));
                const float y = y0 + 6.0f * std::sin(0.3f * i) + static_cast<float>(rng.uniform(-1.5, 1.5));
                d += (i ? " L" : "M") + std::to_string(x) + " " + std::to_string(y);
            }
            svg += "<path d='" + d + "' stroke='black' fill='none'/>";
        }
    }
    test::write_text(dir / "in.svg", svg + "</svg>");
    expect_same_bytes(dir,
                      {"simplify", (dir / "in.svg").string(), "-o", (dir / "s{T}.svg").string(),
                       "-e", "6", "--report", (dir / "r{T}.json").string()},
                      {"s{T}.svg"});
    // A hatching sample, analysed and synthesised in a rectangle.
    test::write_text(dir / "ref.svg", test::hatch_svg(8));
    expect_same_bytes(dir,
                      {"analyze", (dir / "ref.svg").string(), "-e", "3", "-o",
                       (dir / "a{T}.svg").string()},
                      {"a{T}.svg"});
    expect_same_bytes(dir,
                      {"synth", (dir / "ref.svg").string(), "-e", "3", "--rect", "400x300", "-o",
                       (dir / "y{T}.svg").string(), "--rings", "2", "--variation", "0.5"},
                      {"y{T}.svg"});
}

TEST(Threads, PainterlyAndPatternsAreTheSameOnOneThreadAndOnAll) {
    test::TempDir dir;
    for (const char* style : {"painterly", "halftone", "hatching"})
        expect_same_bytes(dir,
                          {"render", "builtin:torus", "--style", style, "--size", "160x120",
                           "--frames", "3", "-o", (dir / (std::string(style) + "{T}.png")).string()},
                          {std::string(style) + "{T}_0000.png", std::string(style) + "{T}_0002.png"});
}

}  // namespace
}  // namespace depict
