// `depict demo` as a runner of data (data/gallery, docs/demo.md): --list and --section, a
// gallery of our own (inputs with fallbacks, copies, several commands, byte comparisons), the
// docs pictures written and checked, and bad gallery documents refused with their JSON paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;
using test::run_cli;

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

TEST(CliDemo, ListNamesEverySectionFile) {
    auto r = run_cli({"demo", "--list", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    // One section per NNN-name.json of data/gallery, its id the name after the number.
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(fs::path(DEPICT_SOURCE_DIR) / "data/gallery")) {
        const std::string n = e.path().filename().string();
        if (std::regex_match(n, std::regex(R"([0-9]{3}-.*\.json)")))
            files.insert(n.substr(4, n.size() - 9));
    }
    std::set<std::string> listed;
    for (const auto& s : j["sections"]) listed.insert(s["id"].get<std::string>());
    EXPECT_EQ(listed, files);
    EXPECT_GE(listed.size(), 15u);
}

TEST(CliDemo, SectionMakesOnlyItAndWhatItNeeds) {
    test::TempDir dir;
    auto r = run_cli({"demo", "-o", (dir / "g").string(), "--size", "80x60", "--section", "toon",
                      "--section", "styles", "--quiet"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string html = test::read_text(dir / "g/index.html");
    EXPECT_NE(html.find("id=\"toon\""), std::string::npos);
    EXPECT_NE(html.find("id=\"styles\""), std::string::npos);
    EXPECT_EQ(html.find("id=\"palette\""), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "g/palette"));
    EXPECT_TRUE(fs::exists(dir / "g/render/bunny_warm.png"));
    // The palette section reads a render of xtoon-orientation: asking for it makes both.
    auto p = run_cli(
        {"demo", "-o", (dir / "p").string(), "--size", "80x60", "--section", "palette", "--quiet"});
    ASSERT_EQ(p.code, 0) << p.err;
    const std::string ph = test::read_text(dir / "p/index.html");
    EXPECT_NE(ph.find("id=\"xtoon-orientation\""), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "p/palette/render_swatch.png"));
}

// A gallery of our own, small enough to check every card.
void write_gallery(const fs::path& g) {
    fs::create_directories(g / "assets");
    test::write_text(g / "assets/note.txt", "copied");
    test::write_text(g / "inputs.json", R"({
      "mesh": {"files": ["/no/such/mesh.ply"], "otherwise": "builtin:sphere"},
      "absent": {"files": ["/no/such/file.glb"]},
      "chain": {"files": ["{absent}"], "otherwise": "{mesh}"}
    })");
    test::write_text(g / "010-one.json", R"({
      "id": "one", "title": "One", "chapter": "2.1", "docs": "docs/render.md",
      "intro": "Intro {{braces}}.",
      "files": [{"from": "{assets}/note.txt", "to": "copied/note.txt"},
                {"from": "{data}/no/such/input.png", "to": "copied/absent.png"}],
      "items": [
        {"title": "Sphere", "figure": "Fig. 2.1",
         "run": ["render", "{chain}", "-o", "{out}/r/sphere.png", "--size", "{size}"],
         "image": "r/sphere.png", "docs": {"doc-sphere.png": "r/sphere.png"}},
        {"title": "Left out: no such input",
         "run": ["render", "{absent}", "-o", "{out}/r/absent.png"], "image": "r/absent.png",
         "docs": {"doc-absent.png": "r/absent.png"}},
        {"title": "Left out: it reads what a left-out item would make",
         "run": ["palette", "{out}/r/absent.png", "-o", "{out}/r/p.json", "--swatch",
                 "{out}/r/p_swatch.png"], "image": "r/p_swatch.png"},
        {"title": "Left out: no such test data",
         "run": ["render", "{data}/no/such.obj", "-o", "{out}/r/x.png"], "image": "r/x.png"},
        {"title": "Twice",
         "run": [["render", "builtin:torus", "-o", "{out}/a/t.png", "--size", "{size}"],
                 ["render", "builtin:torus", "-o", "{out}/b/t.png", "--size", "{size}"]],
         "image": "b/t.png", "identical": {"files": "b", "to": "a"}, "note": "Compared:"}
      ]})");
}

TEST(CliDemo, RunsAGalleryOfItsOwn) {
    test::TempDir dir;
    write_gallery(dir / "data");
    auto r = run_cli({"demo", "--gallery", (dir / "data").string(), "-o", (dir / "g").string(),
                      "--size", "64x48", "--data", (dir / "cache").string(), "--quiet"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string html = test::read_text(dir / "g/index.html");
    EXPECT_EQ(count(html, "<img src="), 2u);
    EXPECT_NE(html.find("Intro {braces}."), std::string::npos);
    EXPECT_NE(html.find("Thesis ch. 2.1"), std::string::npos);
    EXPECT_NE(html.find("Thesis Fig. 2.1"), std::string::npos);
    EXPECT_EQ(html.find("Left out"), std::string::npos);
    // The shown command names the gallery's files relative to it, the input by its fallback.
    EXPECT_NE(html.find("depict render builtin:sphere -o r/sphere.png --size 64x48"),
              std::string::npos);
    EXPECT_NE(html.find("1 of 1 frames byte-identical."), std::string::npos);
    EXPECT_EQ(test::read_text(dir / "g/copied/note.txt"), "copied");
    EXPECT_FALSE(fs::exists(dir / "g/copied/absent.png"));
    EXPECT_EQ(image::read_image(dir / "g/r/sphere.png").width(), 64);
    EXPECT_EQ(count(html, "class=\"copy\""), 2u);  // a copy button under each command
}

TEST(CliDemo, DocsPicturesAreWrittenAndChecked) {
    test::TempDir dir;
    write_gallery(dir / "data");
    const std::vector<std::string> base = {
        "demo",  "--gallery", (dir / "data").string(), "-o", (dir / "g").string(), "--size",
        "64x48", "--quiet"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        return run_cli(a);
    };
    ASSERT_EQ(with({"--docs", (dir / "docs").string()}).code, 0);
    ASSERT_TRUE(fs::exists(dir / "docs/doc-sphere.png"));
    EXPECT_EQ(test::read_text(dir / "docs/doc-sphere.png"),
              test::read_text(dir / "g/r/sphere.png"));
    EXPECT_FALSE(fs::exists(dir / "docs/doc-absent.png"));  // its item was left out
    EXPECT_EQ(with({"--docs-check", (dir / "docs").string()}).code, 0);

    // A picture its item no longer makes: another size, then the same size repainted.
    image::write_png(dir / "docs/doc-sphere.png", image::Image(32, 24));
    auto a = with({"--docs-check", (dir / "docs").string()});
    EXPECT_EQ(a.code, 1);
    EXPECT_NE(a.err.find("doc-sphere.png differs"), std::string::npos) << a.err;
    image::Image painted = image::read_image(dir / "g/r/sphere.png");
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 64; ++x) painted.at(x, y) = glm::vec4(1, 0, 0, 1);
    image::write_png(dir / "docs/doc-sphere.png", painted);
    EXPECT_EQ(with({"--docs-check", (dir / "docs").string()}).code, 1);
    ASSERT_EQ(with({"--docs", (dir / "docs").string()}).code, 0);
    EXPECT_EQ(with({"--docs-check", (dir / "docs").string()}).code, 0);
    // A picture no item names.
    image::write_png(dir / "docs/stray.png", image::Image(4, 4));
    auto s = with({"--docs-check", (dir / "docs").string()});
    EXPECT_EQ(s.code, 1);
    EXPECT_NE(s.err.find("stray.png: no gallery item names it"), std::string::npos) << s.err;
}

TEST(CliDemo, BadGalleryDocumentsAreRefusedWithTheirPath) {
    struct Case {
        std::string file, text, message;
    };
    const std::vector<Case> cases = {
        {"010-a.json", "{\"id\": \"a\",\n \"title\": \"A\",\n \"items\": [}", "010-a.json:3"},
        {"010-a.json", R"({"id": "a", "title": "A", "colour": 1})", "$.colour: unknown key"},
        {"010-a.json", R"({"title": "A"})", "$.id: missing"},
        {"010-a.json", R"({"id": "A B", "title": "A"})", "$.id: an id is lower-case"},
        {"010-a.json", R"({"id": "a", "title": "A", "items": [{"run": ["render", "{nope}"],
          "image": "x.png"}]})",
         "$.items[0].run[1]: unknown variable {nope}"},
        {"010-a.json", R"({"id": "a", "title": "A", "items": [{"title": "x", "image": "x.png"}]})",
         "$.items[0]: an item has either"},
        {"010-a.json", R"({"id": "a", "title": "A", "items": [{"run": ["render"]}]})",
         "$.items[0].image: a shown item names its picture"},
        {"010-a.json", R"({"id": "a", "title": "A", "items": [{"run": ["render"],
          "image": "x.png", "frames": 0}]})",
         "$.items[0].frames"},
        {"010-a.json", R"({"id": "a", "title": "A", "needs": ["b"]})", "$.needs: no section b"},
        {"010-a.json", R"({"id": "a", "title": "A", "items": [{"run": ["render"],
          "image": "x.png", "docs": {"../x.png": "x.png"}}]})",
         "a docs picture is a NAME.png"},
        {"010-a.json", R"({"id": "a", "title": "A", "clean": ["../.."]})",
         "$.clean: a folder inside the gallery"},
        {"inputs.json", R"({"x": {"files": ["{y}"]}, "y": {"files": ["{x}"]}})",
         "inputs that name each other in a circle"},
        {"inputs.json", R"({"out": {"files": []}})", "$.out: a variable of that name exists"},
    };
    for (const auto& c : cases) {
        test::TempDir dir;
        fs::create_directories(dir / "data");
        if (c.file != "010-a.json")
            test::write_text(dir / "data/010-a.json", R"({"id": "a", "title": "A"})");
        test::write_text(dir / "data" / c.file, c.text);
        auto r =
            run_cli({"demo", "--gallery", (dir / "data").string(), "-o", (dir / "g").string()});
        EXPECT_EQ(r.code, 2) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos)
            << "expected '" << c.message << "' in: " << r.err;
        EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "g")) << "a refused gallery wrote " << c.message;
    }
    // Two sections with one id; no section at all; an unknown --section.
    test::TempDir dir;
    fs::create_directories(dir / "data");
    auto r = run_cli({"demo", "--gallery", (dir / "data").string(), "-o", (dir / "g").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no NNN-name.json section"), std::string::npos) << r.err;
    test::write_text(dir / "data/010-a.json", R"({"id": "a", "title": "A"})");
    test::write_text(dir / "data/020-a.json", R"({"id": "a", "title": "A again"})");
    r = run_cli({"demo", "--gallery", (dir / "data").string(), "-o", (dir / "g").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("020-a.json: $.id: a second section a"), std::string::npos) << r.err;
    fs::remove(dir / "data/020-a.json");
    r = run_cli({"demo", "--gallery", (dir / "data").string(), "-o", (dir / "g").string(),
                 "--section", "b"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--section: no section 'b' (valid: a)"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "g"));
    r = run_cli({"demo", "--gallery", (dir / "nowhere").string(), "-o", (dir / "g").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no gallery here"), std::string::npos) << r.err;
    r = run_cli({"demo", "-o", (dir / "g").string(), "--docs-check", (dir / "none").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--docs-check: not a folder"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "g"));
}

}  // namespace
}  // namespace depict
