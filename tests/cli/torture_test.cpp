// The CLI torture test: for every verb that reads a file, damaged inputs — empty, truncated at
// several points, random bytes with the right extension, a folder, a missing file, a huge
// declared size — and for every verb absurd options (negative, NaN, infinite, huge, of the wrong
// type). Each ends with exit code 2, a message naming the input or the option, no file written
// and the input untouched, well within the hang detector's bound.
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "depict/core/rng.h"
#include "depict/image/image.h"
#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;

// A verb that reads one file: its extension, a valid file of that kind, the command for an input
// and an output in `dir`, and a huge-but-well-formed file (a size it must refuse before
// allocating).
struct FileVerb {
    std::string name, ext, valid, huge;
    std::function<std::vector<std::string>(const std::string& in, const fs::path& dir)> args;
};

std::string cube_obj() {
    return "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
           "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\n"
           "f 3 8 7\nf 4 1 5\nf 4 5 8\n";
}
std::string small_svg() {
    return "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='80' viewBox='0 0 100 80'>"
           "<path d='M10 10 L90 70' stroke='black' fill='none'/>"
           "<path d='M10 12 L90 72' stroke='black' fill='none'/>"
           "<path d='M20 60 C40 10 60 10 80 60' stroke='black' fill='none'/></svg>\n";
}
std::string small_png() {
    image::Image img(24, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 24; ++x)
            img.at(x, y) = x < 12 ? glm::vec4(0.8f, 0.1f, 0.1f, 1) : glm::vec4(0.1f, 0.2f, 0.9f, 1);
    return image::encode_png(img);
}
// A PNG whose header declares 60 000 × 60 000 pixels (and whose data is a few bytes).
std::string huge_png() {
    std::string png = test::encode_png_raw(1, 1, 3, 8, {10, 20, 30});
    auto put32 = [&](std::size_t at, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) png[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xFF);
    };
    put32(16, 60000), put32(20, 60000);
    put32(29, test::crc32(png.substr(12, 17)));  // the IHDR chunk's CRC over type and data
    return png;
}

std::vector<FileVerb> file_verbs() {
    auto out = [](const fs::path& dir, const char* name) { return (dir / name).string(); };
    return {
        {"render", ".obj", cube_obj(),
         "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4000000000\n",
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"render", in, "-o", out(d, "o.png"), "--size", "32x24",
                                             "--mesh-timeout", "2"};
         }},
        {"lines", ".ply",
         "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
         "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
         "property float z\nelement face 4000000000\nproperty list uchar int vertex_indices\n"
         "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"lines", in, "-o", out(d, "o.svg"), "--size", "32x24",
                                             "--mesh-timeout", "2"};
         }},
        {"draw", ".svg", small_svg(),
         "<svg xmlns='http://www.w3.org/2000/svg' width='1e12' height='1e12'>"
         "<path d='M0 0 L1 1' stroke='black'/></svg>",
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"draw", in, "-o", out(d, "o.png")};
         }},
        {"simplify", ".svg", small_svg(),
         "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 1e300 1e300'>"
         "<path d='M0 0 L1 1' stroke='black'/></svg>",
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"simplify", in, "-o", out(d, "o.svg"), "-e", "4"};
         }},
        {"simplify-scap", ".scap", "#100 80\n@1\n{\n#0 0\n10 10 0\n90 70 0\n}\n{\n#1 0\n10 12 0\n90 72 0\n}\n",
         "#1e30 1e30\n@1\n{\n#0 0\n10 10 0\n90 70 0\n}\n",
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"simplify", in, "-o", out(d, "o.svg"), "-e", "4"};
         }},
        {"analyze", ".svg", small_svg(),
         "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'><path d='M0 0 L1e30 "
         "1e30' stroke='black'/></svg>",
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"analyze", in, "-e", "3", "-o", out(d, "o.svg")};
         }},
        {"synth", ".svg", small_svg(),
         "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'><path d='M0 0 L1e30 "
         "1e30' stroke='black'/></svg>",
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"synth", in, "-e", "3", "--rect", "100x80", "-o",
                                             out(d, "o.svg")};
         }},
        {"palette", ".png", small_png(), huge_png(),
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"palette", in, "-o", out(d, "p.json")};
         }},
        {"recolor", ".png", small_png(), huge_png(),
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"recolor", in, "-o", out(d, "r.png"), "--edit",
                                             "1:lightness=-10"};
         }},
        {"toon-texture", ".json",
         R"({"width": 64, "height": 16, "base": {"ramp": ["#000000", "#ffffff"]}})",
         R"({"width": 1000000000, "height": 1000000000, "base": {"ramp": ["#000000"]}})",
         [=](const std::string& in, const fs::path& d) {
             return std::vector<std::string>{"toon-texture", in, "-o", out(d, "t.png")};
         }},
    };
}

struct Outcome {
    test::CliResult r;
    double seconds;
};
Outcome run_timed(const std::vector<std::string>& args) {
    const auto t0 = std::chrono::steady_clock::now();
    Outcome o{test::run_cli(args), 0};
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return o;
}

// Everything in `dir` but the input (what a successful run wrote).
void remove_all_but(const fs::path& dir, const fs::path& keep) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path() != keep) fs::remove_all(e.path());
}

// The hang detector: far above any of these commands' time (a mesh reader's limit is 10 s).
constexpr double kBoundSeconds = 60.0;

TEST(CliTorture, DamagedInputsEndWithExit2AndNothingWritten) {
    Rng rng(2022);
    for (const FileVerb& v : file_verbs()) {
        SCOPED_TRACE(v.name);
        test::TempDir dir;
        const std::string in = (dir / ("in" + v.ext)).string();
        // The valid file works (so the damage, not the command line, is what fails below).
        std::vector<std::pair<std::string, std::string>> cases;
        if (!v.valid.empty()) {
            test::write_text(in, v.valid);
            const auto ok = test::run_cli(v.args(in, dir.path()));
            ASSERT_EQ(ok.code, 0) << ok.err;
            remove_all_but(dir.path(), in);
            for (std::size_t cut : {v.valid.size() / 3, v.valid.size() / 2, v.valid.size() * 2 / 3})
                cases.push_back({"truncated at " + std::to_string(cut), v.valid.substr(0, cut)});
        }
        cases.push_back({"empty", ""});
        std::string noise(512, '\0');
        for (char& c : noise) c = static_cast<char>(rng.next_u32() & 0xFF);
        cases.push_back({"random bytes", noise});
        cases.push_back({"huge declared size", v.huge});
        for (const auto& [what, bytes] : cases) {
            test::write_text(in, bytes);
            const int before = test::count_files(dir.path());
            const Outcome o = run_timed(v.args(in, dir.path()));
            // A truncated file may still be a valid (smaller) input: then it must work.
            if (o.r.code == 0 && what.rfind("truncated", 0) == 0) {
                remove_all_but(dir.path(), in);
                continue;
            }
            EXPECT_EQ(o.r.code, 2) << what << ": " << o.r.err;
            EXPECT_NE(o.r.err.find(in), std::string::npos) << what << ": " << o.r.err;
            EXPECT_EQ(test::count_files(dir.path()), before) << what;
            EXPECT_EQ(test::read_text(in), bytes) << what << ": the input was changed";
            EXPECT_LT(o.seconds, kBoundSeconds) << what;
        }
        // A folder where the file should be, and no file at all.
        fs::remove(in);
        fs::create_directory(in);
        auto folder = run_timed(v.args(in, dir.path()));
        EXPECT_EQ(folder.r.code, 2) << "a folder: " << folder.r.err;
        EXPECT_NE(folder.r.err.find(in), std::string::npos) << folder.r.err;
        fs::remove(in);
        auto missing = run_timed(v.args(in, dir.path()));
        EXPECT_EQ(missing.r.code, 2) << "missing: " << missing.r.err;
        EXPECT_NE(missing.r.err.find(in), std::string::npos) << missing.r.err;
        EXPECT_EQ(test::count_files(dir.path()), 0);
        // An unreadable file: only meaningful when not root (root reads it anyway).
        if (::geteuid() != 0 && !v.valid.empty()) {
            test::write_text(in, v.valid);
            ::chmod(in.c_str(), 0);
            auto locked = run_timed(v.args(in, dir.path()));
            EXPECT_EQ(locked.r.code, 2) << "unreadable: " << locked.r.err;
            EXPECT_NE(locked.r.err.find(in), std::string::npos) << locked.r.err;
            ::chmod(in.c_str(), 0644);
        }
    }
}

TEST(CliTorture, AbsurdOptionsEndWithExit2AndNothingWritten) {
    test::TempDir dir;
    test::write_text(dir / "in.svg", small_svg());
    test::write_text(dir / "in.png", small_png());
    test::write_text(dir / "in.obj", cube_obj());
    const std::string svg = (dir / "in.svg").string(), png = (dir / "in.png").string(),
                      obj = (dir / "in.obj").string(), o_svg = (dir / "o.svg").string(),
                      o_png = (dir / "o.png").string(), o_json = (dir / "o.json").string();
    struct Case {
        std::vector<std::string> args;
        std::string names;  // the option (or value) the message must name
    };
    const std::vector<Case> cases = {
        {{"render", obj, "-o", o_png, "--size", "-5x3"}, "--size"},
        {{"render", obj, "-o", o_png, "--size", "nanxnan"}, "--size"},
        {{"render", obj, "-o", o_png, "--size", "99999999x2"}, "--size"},
        {{"render", obj, "-o", o_png, "--frames", "-1"}, "--frames"},
        {{"render", obj, "-o", o_png, "--frames", "1000000000000"}, "--frames"},
        {{"render", obj, "-o", o_png, "--frames", "three"}, "--frames"},
        {{"render", obj, "-o", o_png, "--fov", "nan"}, "--fov"},
        {{"render", obj, "-o", o_png, "--fov", "inf"}, "--fov"},
        {{"render", obj, "-o", o_png, "--max-triangles", "0"}, "--max-triangles"},
        {{"render", obj, "-o", o_png, "--max-triangles", "-3"}, "--max-triangles"},
        {{"render", obj, "-o", o_png, "--mesh-timeout", "nan"}, "--mesh-timeout"},
        {{"render", obj, "-o", o_png, "--mesh-timeout", "-1"}, "--mesh-timeout"},
        {{"render", obj, "-o", o_png, "--threads", "-2"}, "--threads"},
        {{"render", obj, "-o", o_png, "--threads", "many"}, "--threads"},
        {{"lines", obj, "-o", o_svg, "--size", "0x0"}, "--size"},
        {{"lines", obj, "-o", o_svg, "--mesh-timeout", "inf"}, "--mesh-timeout"},
        {{"draw", svg, "-o", o_png, "--size", "-1x-1"}, "--size"},
        {{"simplify", svg, "-o", o_svg, "-e", "nan"}, "must be > 0"},
        {{"simplify", svg, "-o", o_svg, "-e", "inf"}, "must be > 0"},
        {{"simplify", svg, "-o", o_svg, "-e", "-4"}, "must be > 0"},
        {{"simplify", svg, "-o", o_svg, "-e", "1e30"}, "larger than the drawing"},
        {{"simplify", svg, "-o", o_svg, "-e", "four"}, "--epsilon"},
        {{"simplify", svg, "-o", o_svg, "-e", "4", "--smooth", "-1"}, "--smooth"},
        {{"simplify", svg, "-o", o_svg, "-e", "4", "--color-range", "nan"}, "--color-range"},
        {{"oversketch", svg, svg, "-o", o_svg, "-e", "4", "--sketch-weight", "-2"}, "weight"},
        {{"analyze", svg, "-e", "nan", "-o", o_svg}, "--scale"},
        {{"analyze", svg, "-e", "-3", "-o", o_svg}, "--scale"},
        {{"analyze", svg, "-e", "inf", "-o", o_svg}, "--scale"},
        {{"synth", svg, "-e", "nan", "--rect", "100x80", "-o", o_svg}, "--scale"},
        {{"synth", svg, "-e", "3", "--rect", "-100x80", "-o", o_svg}, "--rect"},
        {{"synth", svg, "-e", "3", "--rect", "100x80", "--rings", "-1", "-o", o_svg}, "rings"},
        {{"palette", png, "-o", o_json, "--max-colors", "-1"}, "--max-colors"},
        {{"palette", png, "-o", o_json, "--max-colors", "lots"}, "--max-colors"},
        {{"recolor", png, "-o", o_png, "--edit", "1:lightness=nan"}, "lightness"},
        {{"toon-texture", "receding", "-o", o_png, "--resize", "-4x2"}, "--resize"},
        {{"color", "convert", "--from", "lab", "--to", "srgb", "nan", "0", "0"}, "nan"},
        {{"color", "delta", "50", "0", "0", "inf", "0", "0"}, "inf"},
        {{"demo", "-o", (dir / "g").string(), "--size", "-1x-1"}, "--size"},
    };
    const std::string before_svg = test::read_text(svg), before_png = test::read_text(png);
    for (const Case& c : cases) {
        const int files = test::count_files(dir.path());
        const Outcome o = run_timed(c.args);
        EXPECT_EQ(o.r.code, 2) << c.args[0] << " " << c.names << ": " << o.r.err;
        EXPECT_NE(o.r.err.find(c.names), std::string::npos)
            << c.args[0] << ": the message does not name " << c.names << ": " << o.r.err;
        EXPECT_EQ(test::count_files(dir.path()), files) << c.args[0] << " " << c.names;
        EXPECT_FALSE(fs::exists(dir / "g")) << "demo wrote its gallery";
        EXPECT_LT(o.seconds, kBoundSeconds);
    }
    EXPECT_EQ(test::read_text(svg), before_svg);
    EXPECT_EQ(test::read_text(png), before_png);
}

}  // namespace
}  // namespace depict
