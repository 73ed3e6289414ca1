// depict studio under a virtual X server (xvfb-run, Mesa's llvmpipe): its pictures are
// `depict render`'s, byte for byte, for every renderer and frame; an edit through the panel's
// code path (`set`) changes the picture and saves a style the CLI renders identically; hot
// reload follows renames, in-place writes, bad files and textures; bad inputs end with exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;
using test::TempDir;

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

#ifdef DEPICT_HAVE_STUDIO
constexpr bool kStudioBuilt = true;
#else
constexpr bool kStudioBuilt = false;
#endif

#define REQUIRE_STUDIO() \
    if (!kStudioBuilt) GTEST_SKIP() << "this build has no studio (it needs GLFW and libimgui-dev)"

#define REQUIRE_XVFB() \
    REQUIRE_STUDIO();  \
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh)"

struct Child {
    pid_t pid = -1;
    fs::path out, err;
};

// `depict studio ARGS` in a fresh virtual X server, started in `dir`; without `display`, with
// no display at all.
Child spawn_studio(const fs::path& dir, const std::vector<std::string>& args, bool display = true) {
    Child c;
    c.out = dir / "studio.out";
    c.err = dir / "studio.err";
    c.pid = fork();
    if (c.pid == 0) {
        if (chdir(dir.c_str()) != 0) _exit(126);
        FILE* o = std::freopen(c.out.c_str(), "w", stdout);
        FILE* e = std::freopen(c.err.c_str(), "w", stderr);
        (void)o, (void)e;
        std::vector<std::string> all;
        if (display) all = {"xvfb-run", "-a", "-s", "-screen 0 1280x800x24"};
        all.push_back(DEPICT_CLI_PATH);
        all.push_back("studio");
        all.insert(all.end(), args.begin(), args.end());
        if (!display) unsetenv("DISPLAY"), unsetenv("WAYLAND_DISPLAY");
        std::vector<char*> argv;
        for (auto& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        execvp(argv[0], argv.data());
        _exit(127);
    }
    return c;
}

test::CliResult wait_for(const Child& c) {
    test::CliResult r;
    int status = 0;
    waitpid(c.pid, &status, 0);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = test::read_text(c.out);
    r.err = test::read_text(c.err);
    return r;
}

test::CliResult run_studio(const fs::path& dir, const std::vector<std::string>& args,
                           bool display = true) {
    return wait_for(spawn_studio(dir, args, display));
}

bool same_bytes(const fs::path& a, const fs::path& b) {
    return fs::exists(a) && fs::exists(b) && test::read_text(a) == test::read_text(b);
}

// Wait (at most 60 s) for a file the studio writes.
bool appears(const fs::path& p) {
    for (int i = 0; i < 600 && !fs::exists(p); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return fs::exists(p);
}

// Every renderer family, including the stateful ones at a later frame (strokes aged, pattern
// tracked, the motion map against the frame before): the studio's screenshot is the file
// `depict render` writes for that style, mesh, size and frame.
TEST(Studio, ScreenshotsAreDepictRendersFramesForEveryRenderer) {
    REQUIRE_XVFB();
    TempDir dir;
    const std::vector<std::string> styles = {
        "warm",           "lambert",      "phong",     "xtoon-dof-blur",
        "xtoon-layers",   "xtoon-motion", "halftone",  "hatching-highlight",
        "hatching-three", "paper",        "painterly", "painterly-layers"};
    std::string exec;
    for (const auto& s : styles) exec += "load-style " + s + "; screenshot " + s + ".png; ";
    exec += "quit";
    // A short move, so that frame 2 differs from frame 0 and the state carried matters.
    const std::string path = "orbit:30,-10+dolly:0.9";
    const auto r = run_studio(dir.path(), {"builtin:torus", "--size", "96x72", "--frames", "3",
                                           "--camera-path", path, "--exec", "frame 2; " + exec});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const auto& s : styles) {
        const auto c = test::run_cli({"render", "builtin:torus", "--size", "96x72", "--frames", "3",
                                      "--camera-path", path, "--style", s, "-o",
                                      (dir / ("cli_" + s + ".png")).string(), "-q"});
        ASSERT_EQ(c.code, 0) << c.err;
        EXPECT_TRUE(same_bytes(dir / (s + ".png"), dir / ("cli_" + s + "_0002.png")))
            << s << ": the studio's frame 2 is not depict render's";
    }
    // Scrubbing back replays from frame 0: frame 1 after frame 2 is the CLI's frame 1.
    const auto back =
        run_studio(dir.path(), {"builtin:torus", "--size", "96x72", "--frames", "3",
                                "--camera-path", path, "--style", "painterly", "--exec",
                                "frame 2; screenshot two.png; frame 1; "
                                "screenshot one.png; quit"});
    ASSERT_EQ(back.code, 0) << back.err;
    EXPECT_TRUE(same_bytes(dir / "one.png", dir / "cli_painterly_0001.png"));
    EXPECT_FALSE(same_bytes(dir / "one.png", dir / "two.png"));
    // Recording plays the timeline from the current frame: the CLI's sequence, file by file.
    const auto rec = run_studio(
        dir.path(), {"builtin:torus", "--size", "96x72", "--frames", "3", "--camera-path", path,
                     "--style", "halftone", "--exec", "record rec 3; quit"});
    ASSERT_EQ(rec.code, 0) << rec.err;
    for (int i = 0; i < 3; ++i) {
        const std::string n = "_000" + std::to_string(i) + ".png";
        EXPECT_TRUE(same_bytes(dir / ("rec" + n), dir / ("cli_halftone" + n))) << "frame " << i;
    }
}

// The colour source from the panel (its script command: set color material): the studio
// shows the milk truck in its materials as depict render --color shows it, byte for byte.
TEST(Studio, MaterialsColourTheStudiosPictureAsTheyColourTheClis) {
    REQUIRE_XVFB();
    DEPICT_REQUIRE_DATA(truck, "usr/share/assimp/models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf");
    TempDir dir;
    const auto r =
        run_studio(dir.path(), {truck.string(), "--size", "128x96", "--style", "hatching", "--exec",
                                "screenshot plain.png; set color material; screenshot "
                                "material.png; set color tint; screenshot tint.png; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* c : {"material", "tint"}) {
        const auto cli = test::run_cli({"render", truck.string(), "--size", "128x96", "--style",
                                        "hatching", "--color", c, "-o",
                                        (dir / (std::string("cli_") + c + ".png")).string(), "-q"});
        ASSERT_EQ(cli.code, 0) << cli.err;
        EXPECT_TRUE(
            same_bytes(dir / (std::string(c) + ".png"), dir / (std::string("cli_") + c + ".png")))
            << c;
        EXPECT_FALSE(same_bytes(dir / (std::string(c) + ".png"), dir / "plain.png")) << c;
    }
}

// Orthographic views in the studio: the file's orthographic camera and --orthographic give the
// CLI's bytes; `camera perspective` then `camera orthographic` (the panel's checkbox) comes back
// to the same view, the perspective one in between a different picture.
TEST(Studio, OrthographicViewsAreTheClis) {
    REQUIRE_XVFB();
    DEPICT_REQUIRE_DATA(cams, "usr/share/assimp/models/glTF2/cameras/Cameras.gltf");
    TempDir dir;
    auto r =
        run_studio(dir.path(), {cams.string(), "--camera", "nodes[2]", "--size", "120x90", "--exec",
                                "screenshot file.png; camera perspective; screenshot "
                                "persp.png; camera orthographic; screenshot back.png; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto cli = test::run_cli({"render", cams.string(), "--camera", "nodes[2]", "--size", "120x90",
                              "-o", (dir / "cli_file.png").string(), "-q"});
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_TRUE(same_bytes(dir / "file.png", dir / "cli_file.png"));
    EXPECT_FALSE(same_bytes(dir / "file.png", dir / "persp.png"));
    EXPECT_LT(test::fraction_different(image::read_image(dir / "file.png"),
                                       image::read_image(dir / "back.png"), 2.0f / 255.0f),
              2e-3);
    r = run_studio(dir.path(), {"builtin:pair", "--orthographic", "--size", "120x90", "--style",
                                "xtoon-plastic", "--exec", "screenshot o.png; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    cli = test::run_cli({"render", "builtin:pair", "--orthographic", "--size", "120x90", "--style",
                         "xtoon-plastic", "-o", (dir / "cli_o.png").string(), "-q"});
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_TRUE(same_bytes(dir / "o.png", dir / "cli_o.png"));
}

// The file's animation in the studio: Collada's 64 nested turning boxes; its frame 1 is the
// CLI's frame 1, byte for byte, and not its frame 0.
TEST(Studio, TheFilesAnimationPlaysAsInTheCli) {
    REQUIRE_XVFB();
    DEPICT_REQUIRE_DATA(
        anim, "usr/share/assimp/models/Collada/anims_with_full_rotations_between_keys.DAE");
    TempDir dir;
    const auto r = run_studio(
        dir.path(), {anim.string(), "--animation", "0", "--fps", "0.5", "--size", "160x120",
                     "--exec", "screenshot f0.png; frame 1; screenshot f1.png; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto cli =
        test::run_cli({"render", anim.string(), "--animation", "0", "--fps", "0.5", "--size",
                       "160x120", "--frame-range", "1:1", "-o", (dir / "cli.png").string(), "-q"});
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_TRUE(same_bytes(dir / "f1.png", dir / "cli_0001.png"));
    EXPECT_FALSE(same_bytes(dir / "f0.png", dir / "f1.png"));
}

// A skinned mesh in the studio: glTF2/simple_skin bent by its bones at frame 2 (1 s at fps 2),
// hatched: the studio's frame is the CLI's, byte for byte (the deformed vertices and the
// pattern tracked over the frames before), and not the straight strip of frame 0.
TEST(Studio, ASkinnedMeshBendsAsInTheCli) {
    REQUIRE_XVFB();
    DEPICT_REQUIRE_DATA(skin, "usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf");
    TempDir dir;
    const auto r = run_studio(dir.path(), {skin.string(), "--animation", "0", "--fps", "2",
                                           "--style", "hatching", "--size", "160x120", "--exec",
                                           "frame 2; screenshot f2.png; frame 0; screenshot "
                                           "f0.png; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto cli = test::run_cli({"render", skin.string(), "--animation", "0", "--fps", "2",
                                    "--style", "hatching", "--size", "160x120", "--frame-range",
                                    "2:2", "-o", (dir / "cli.png").string(), "-q"});
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_TRUE(same_bytes(dir / "f2.png", dir / "cli_0002.png"));
    EXPECT_FALSE(same_bytes(dir / "f0.png", dir / "f2.png"));
}

// A scene document in the studio: its composite is `depict render scene.json`'s at each frame
// (a hatched torus, which tracks its pattern, beside a flat sphere); edit-style picks the style
// the commands edit, and the edited scene is the CLI's with that edit in the document.
TEST(Studio, ASceneDocumentIsTheClisAndEachStyleIsEdited) {
    REQUIRE_XVFB();
    TempDir dir;
    auto scene = [](const char* sphere) {
        return std::string(R"({"meshes": "builtin:pair", "styles": {"ink": "hatching",
            "flat": {"renderer": "toon", "toon": {"ramp": [")") +
               sphere + R"("]}}}, "style": "flat",
            "objects": [{"match": "torus", "style": "ink"}], "background": "#ffeecc",
            "size": [120, 80], "frames": 3, "camera": {"path": "orbit:30"}})";
    };
    test::write_text(dir / "scene.json", scene("#ff0000"));
    test::write_text(dir / "green.json", scene("#00ff00"));
    const auto r = run_studio(
        dir.path(), {"scene.json", "--exec",
                     "screenshot s0.png; frame 2; screenshot s2.png; edit-style flat; set "
                     "toon.ramp [\"#00ff00\"]; screenshot e2.png; edit-style nope; quit"});
    EXPECT_EQ(r.code, 2) << r.err;  // the last command names a style the scene lacks
    EXPECT_NE(r.err.find("edit-style nope: the scene has no such style (ink, flat)"),
              std::string::npos)
        << r.err;
    for (const char* doc : {"scene", "green"}) {
        const auto cli = test::run_cli({"render", (dir / (std::string(doc) + ".json")).string(),
                                        "-o", (dir / (std::string(doc) + ".png")).string(), "-q"});
        ASSERT_EQ(cli.code, 0) << cli.err;
    }
    EXPECT_TRUE(same_bytes(dir / "s0.png", dir / "scene_0000.png"));
    EXPECT_TRUE(same_bytes(dir / "s2.png", dir / "scene_0002.png"));
    EXPECT_TRUE(same_bytes(dir / "e2.png", dir / "green_0002.png"));
    EXPECT_FALSE(same_bytes(dir / "s2.png", dir / "e2.png"));
}

// --lights file and --color in the studio: the CLI's bytes, and the file's lights kept in the
// style document (save-style, then the CLI with that style, gives the same picture again).
TEST(Studio, TheFilesLightsAndColourAreTheClis) {
    REQUIRE_XVFB();
    DEPICT_REQUIRE_DATA(lamp, "usr/share/assimp/models/Collada/lights.dae");
    TempDir dir;
    const auto r = run_studio(
        dir.path(), {lamp.string(), "--style", "lambert", "--lights", "file", "--color", "material",
                     "--size", "120x90", "--exec", "screenshot s.png; save-style lit.json; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto cli =
        test::run_cli({"render", lamp.string(), "--style", "lambert", "--lights", "file", "--color",
                       "material", "--size", "120x90", "-o", (dir / "cli.png").string(), "-q"});
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_TRUE(same_bytes(dir / "s.png", dir / "cli.png"));
    cli = test::run_cli({"render", lamp.string(), "--style", (dir / "lit.json").string(), "--size",
                         "120x90", "-o", (dir / "saved.png").string(), "-q"});
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_TRUE(same_bytes(dir / "saved.png", dir / "cli.png"));
    const auto bad =
        run_studio(dir.path(), {"builtin:sphere", "--lights", "lamp", "--exec", "quit"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--lights lamp: give style"), std::string::npos) << bad.err;
}

TEST(Studio, SetChangesThePictureAndSaveStyleRoundTripsThroughTheCli) {
    REQUIRE_XVFB();
    TempDir dir;
    test::write_text(dir / "edit.txt",
                     "# the panel's code path, as a script\n"
                     "screenshot before.png\n"
                     "set pattern.period 4.5\n"
                     "set toon.ramp [\"#101040\", \"#8080c0\", \"#f0f0ff\"]\n"
                     "set lights[0].direction [0.5, 0.6, 0.7]\n"
                     "screenshot after.png\n"
                     "save-style saved.json\n"
                     "report report.json\n"
                     "quit\n");
    const auto r = run_studio(dir.path(), {"builtin:sphere", "--size", "120x90", "--style",
                                           "halftone", "--script", "edit.txt"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(same_bytes(dir / "before.png", dir / "after.png"));
    const auto c =
        test::run_cli({"render", "builtin:sphere", "--size", "120x90", "--style",
                       (dir / "saved.json").string(), "-o", (dir / "cli.png").string(), "-q"});
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_TRUE(same_bytes(dir / "after.png", dir / "cli.png"));
    const auto saved = nlohmann::json::parse(test::read_text(dir / "saved.json"));
    EXPECT_EQ(saved["pattern"]["period"], 4.5);
    EXPECT_EQ(saved["toon"]["ramp"].size(), 3u);
    const auto report = nlohmann::json::parse(test::read_text(dir / "report.json"));
    EXPECT_EQ(report["error"], "");
    EXPECT_EQ(report["renderer"], "halftone");
}

// A bad value through `set` keeps the last good style and says why, naming the JSON path.
TEST(Studio, ABadSetKeepsTheLastGoodPictureAndReportsTheError) {
    REQUIRE_XVFB();
    TempDir dir;
    const auto r = run_studio(
        dir.path(), {"builtin:torus", "--size", "64x48", "--style", "warm", "--exec",
                     "screenshot a.png; set lambert.ambient 7; screenshot b.png; report r.json; "
                     "set nonsense.key 1; report r2.json; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(same_bytes(dir / "a.png", dir / "b.png"));
    const std::string e = nlohmann::json::parse(test::read_text(dir / "r.json"))["error"];
    EXPECT_NE(e.find("lambert.ambient: must be in [0, 1], got 7"), std::string::npos) << e;
    const std::string e2 = nlohmann::json::parse(test::read_text(dir / "r2.json"))["error"];
    EXPECT_NE(e2.find("nonsense.key: not a style parameter"), std::string::npos) << e2;
    EXPECT_NE(r.err.find("--exec:"), std::string::npos) << "a script's failed set is warned about";
}

// Hot reload: a save by rename, a half-written file (kept out, its error shown), an in-place
// write, and a texture the style names.
TEST(Studio, HotReloadFollowsRenamesInPlaceWritesErrorsAndTextures) {
    REQUIRE_XVFB();
    TempDir dir;
    auto style_with = [](const std::string& ramp) {
        return "{\"renderer\": \"toon\", \"toon\": {\"ramp\": " + ramp + "}}\n";
    };
    test::write_text(dir / "s.json", style_with("[\"#000000\", \"#ffffff\"]"));
    test::write_text(dir / "run.txt",
                     "screenshot 0.png\nwait-reload 20000\nscreenshot 1.png\n"
                     "wait-reload 20000\nscreenshot 2.png\nreport bad.json\n"
                     "wait-reload 20000\nscreenshot 3.png\n"
                     "wait-reload 20000\nscreenshot 4.png\nquit\n");
    const Child c = spawn_studio(dir.path(), {"builtin:sphere", "--size", "64x48", "--style",
                                              "s.json", "--script", "run.txt"});
    ASSERT_TRUE(appears(dir / "0.png"));
    // 1: an editor's save: a new file renamed over the old one.
    test::write_text(dir / "s.json.tmp", style_with("[\"#400000\", \"#ff8080\"]"));
    fs::rename(dir / "s.json.tmp", dir / "s.json");
    ASSERT_TRUE(appears(dir / "1.png"));
    // 2: half a file, in place: the last good style stays, the error is shown.
    test::write_text(dir / "s.json", "{\"renderer\": \"toon\", \"toon\": {\"ramp\": [\"#4");
    ASSERT_TRUE(appears(dir / "bad.json"));
    // 3: in place again, valid, now naming a texture.
    test::write_text(dir / "ramp.png",
                     image::encode_png(test::bands_image({"#002200", "#22ff22"}, 4, 1)));
    test::write_text(dir / "s.json",
                     "{\"renderer\": \"toon\", \"toon\": {\"texture\": \"ramp.png\"}}\n");
    ASSERT_TRUE(appears(dir / "3.png"));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    // 4: the texture changes, the style file does not.
    test::write_text(dir / "ramp2.png",
                     image::encode_png(test::bands_image({"#000044", "#8888ff"}, 4, 1)));
    fs::rename(dir / "ramp2.png", dir / "ramp.png");
    const auto r = wait_for(c);
    ASSERT_EQ(r.code, 0) << r.err;

    auto render = [&](const std::string& name) {
        const auto cli =
            test::run_cli({"render", "builtin:sphere", "--size", "64x48", "--style",
                           (dir / "s.json").string(), "-o", (dir / name).string(), "-q"});
        EXPECT_EQ(cli.code, 0) << cli.err;
    };
    EXPECT_FALSE(same_bytes(dir / "0.png", dir / "1.png")) << "the rename was not picked up";
    EXPECT_TRUE(same_bytes(dir / "1.png", dir / "2.png")) << "a bad file replaced the picture";
    const std::string e = nlohmann::json::parse(test::read_text(dir / "bad.json"))["error"];
    EXPECT_NE(e.find("s.json"), std::string::npos) << e;
    EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
    EXPECT_FALSE(same_bytes(dir / "2.png", dir / "3.png"));
    render("cli4.png");
    EXPECT_TRUE(same_bytes(dir / "4.png", dir / "cli4.png")) << "the texture change was missed";
    EXPECT_FALSE(same_bytes(dir / "3.png", dir / "4.png"));
}

// The canvas: a scripted session's saved files are the batch verbs' for the same inputs and
// parameters (simplify at ε, a level of a --lod series, oversketch of the same stroke), undo and
// redo return exactly to earlier drawings, and a refused action changes nothing.
TEST(Studio, CanvasSessionSavesWhatTheBatchVerbsWrite) {
    REQUIRE_XVFB();
    TempDir dir;
    test::write_text(dir / "in.svg", test::hatch_svg(6));
    const std::string stroke = "20,30 60,40 110,52";
    test::write_text(dir / "run.txt",
                     "epsilon 10\nsave a.svg\nsave a.png\n"
                     "lod 5,10,20\nlevel 2\nsave lod.svg\nlod off\n"
                     "stroke " +
                         stroke +
                         "\nsave-drawing over.svg\n"
                         "undo\nsave-drawing undone.svg\nredo\nsave-drawing redone.svg\n"
                         "undo\nepsilon 0\nsave b.svg\nsave-report r.json\nquit\n");
    const auto r = run_studio(dir.path(), {"in.svg", "--script", "run.txt"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("run.txt:15:"), std::string::npos) << "the refused epsilon is warned";
    auto cli = [&](std::vector<std::string> args) {
        const auto c = test::run_cli(args);
        EXPECT_EQ(c.code, 0) << c.err;
    };
    const std::string in = (dir / "in.svg").string();
    cli({"simplify", in, "-e", "10", "-o", (dir / "cli.svg").string(), "-q"});
    cli({"simplify", in, "-e", "10", "-o", (dir / "cli.png").string(), "-q"});
    cli({"simplify", in, "--lod", "5,10,20", "-o", (dir / "cli_lod.svg").string(), "-q"});
    test::write_text(dir / "stroke.svg",
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"200\" "
                     "viewBox=\"0 0 200 200\">\n<path d=\"M 20 30 L 60 40 L 110 52\" fill=\"none\" "
                     "stroke=\"#000000\" stroke-width=\"2\"/>\n</svg>\n");
    cli({"oversketch", in, (dir / "stroke.svg").string(), "-e", "10", "-o",
         (dir / "cli_over.svg").string(), "-q"});
    cli({"draw", in, "-o", (dir / "cli_in.svg").string(), "-q"});
    EXPECT_TRUE(same_bytes(dir / "a.svg", dir / "cli.svg"));
    EXPECT_TRUE(same_bytes(dir / "a.png", dir / "cli.png"));
    EXPECT_TRUE(same_bytes(dir / "lod.svg", dir / "cli_lod_0002.svg"));
    EXPECT_TRUE(same_bytes(dir / "over.svg", dir / "cli_over.svg"));
    EXPECT_TRUE(same_bytes(dir / "undone.svg", dir / "cli_in.svg"));
    EXPECT_TRUE(same_bytes(dir / "redone.svg", dir / "over.svg"));
    EXPECT_TRUE(same_bytes(dir / "b.svg", dir / "a.svg")) << "a refused ε changed the result";
    const auto rep = nlohmann::json::parse(test::read_text(dir / "r.json"));
    EXPECT_NE(rep["error"].get<std::string>().find("epsilon must be > 0"), std::string::npos);
    EXPECT_EQ(rep["epsilon"], 10.0);
}

// The automatic ε and the merge cues of the canvas are depict simplify's: same bytes.
TEST(Studio, CanvasAutomaticScaleAndCuesAreTheVerbs) {
    REQUIRE_XVFB();
    TempDir dir;
    test::write_text(dir / "in.svg", test::hatch_svg(6));
    const auto r = run_studio(dir.path(), {"in.svg", "--exec",
                                           "epsilon auto; option corner-angle 60; "
                                           "option overlap-turn 45; option crossing-angle 60; "
                                           "option cover-angle 20; save a.svg; "
                                           "option corner-angle 0; option crossing-angle 95; "
                                           "option cover-angle 91; save b.svg; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("corner-angle"), std::string::npos) << "the refused angle is warned";
    EXPECT_NE(r.err.find("crossing-angle"), std::string::npos) << "the refused angle is warned";
    EXPECT_NE(r.err.find("cover-angle"), std::string::npos) << "the refused angle is warned";
    const auto c = test::run_cli({"simplify", (dir / "in.svg").string(), "--corner-angle", "60",
                                  "--overlap-turn", "45", "--crossing-angle", "60", "--cover-angle",
                                  "20", "-o", (dir / "cli.svg").string(), "-q"});
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_TRUE(same_bytes(dir / "a.svg", dir / "cli.svg"));
    EXPECT_TRUE(same_bytes(dir / "b.svg", dir / "a.svg")) << "a refused angle changed the result";
}

// The live canvas: while ε grows the window shows a preview (the finer result simplified
// again), then the exact result, which is depict simplify's bytes; going back to a scale seen
// before takes the result kept for it, the same bytes again; the preview is an option.
TEST(Studio, CanvasPreviewsThenSettlesOnTheVerbsResult) {
    REQUIRE_XVFB();
    TempDir dir;
    test::write_text(dir / "in.svg", test::hatch_svg(6));
    const auto r = run_studio(
        dir.path(), {"in.svg", "--exec",
                     "option preview on; epsilon 4; wait-frames 30; epsilon 9; wait-frames 30; "
                     "save a.svg; report a.json; epsilon 4; wait-frames 3; save b.svg; "
                     "report b.json; option preview off; epsilon 12; wait-frames 30; save c.svg; "
                     "option preview auto; epsilon 15; wait-frames 30; save d.svg; "
                     "option preview sometimes; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("preview"), std::string::npos) << "the refused value is warned";
    auto cli = [&](const char* eps, const char* out) {
        const auto c = test::run_cli(
            {"simplify", (dir / "in.svg").string(), "-e", eps, "-o", (dir / out).string(), "-q"});
        EXPECT_EQ(c.code, 0) << c.err;
    };
    cli("9", "cli9.svg"), cli("4", "cli4.svg"), cli("12", "cli12.svg"), cli("15", "cli15.svg");
    EXPECT_TRUE(same_bytes(dir / "a.svg", dir / "cli9.svg"));
    EXPECT_TRUE(same_bytes(dir / "b.svg", dir / "cli4.svg"));
    EXPECT_TRUE(same_bytes(dir / "c.svg", dir / "cli12.svg"));
    EXPECT_TRUE(same_bytes(dir / "d.svg", dir / "cli15.svg"));
    const auto a = nlohmann::json::parse(test::read_text(dir / "a.json"));
    EXPECT_GT(a["latency_ms"].get<double>(), 0.0) << "the live result was on screen";
    const auto b = nlohmann::json::parse(test::read_text(dir / "b.json"));
    EXPECT_EQ(b["epsilon"], 4.0);
}

// The 3D view's lines go to the canvas as a drawing, to simplify there.
TEST(Studio, LinesFromThe3DViewGoToTheCanvas) {
    REQUIRE_XVFB();
    TempDir dir;
    const auto r =
        run_studio(dir.path(), {"builtin:torus", "--size", "200x150", "--exec",
                                "send-lines silhouette,crease; save-drawing l.svg; "
                                "epsilon 6; save s.svg; mode 3d; screenshot t.png; quit"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto l = test::run_cli({"simplify", (dir / "l.svg").string(), "-e", "6", "-o",
                                  (dir / "cli.svg").string(), "--json"});
    ASSERT_EQ(l.code, 0) << l.err;
    EXPECT_TRUE(same_bytes(dir / "s.svg", dir / "cli.svg"));
    const auto j = nlohmann::json::parse(l.out);
    EXPECT_GE(j["levels"][0]["input_lines"].get<int>(), 2)
        << "the torus has outer and inner silhouettes";
    EXPECT_TRUE(fs::exists(dir / "t.png"));
}

// The palette tool: a scripted session's files are the ones depict palette and depict recolor
// write for the same picture, options and edits; undo and redo return exactly; refused actions
// (an edit of a prototype that does not exist, a bad option, an unreadable picture to transfer
// from) warn with their line and change nothing.
TEST(Studio, PaletteSessionSavesWhatTheBatchVerbsWrite) {
    REQUIRE_XVFB();
    TempDir dir;
    auto cli = [&](std::vector<std::string> args) {
        args.push_back("-q");
        const auto c = test::run_cli(args);
        ASSERT_EQ(c.code, 0) << c.err;
    };
    const std::string pic = (dir / "pic.png").string(), ref = (dir / "ref.png").string();
    cli({"render", "builtin:torus", "--style", "warm", "--size", "160x120", "-o", pic});
    cli({"render", "builtin:pair", "--style", "dusk", "--size", "160x120", "-o", ref});
    test::write_text(dir / "run.txt",
                     "palette max-colors 5\nedit 1 hue +40\nsave-recolored one.png\n"
                     "edit 2 lightness +10\n"
                     "save-palette p.json\nsave-palette p.gpl\nsave-recolored r.png\n"
                     "save-target t.json\nsave-swatch s.svg\nsave-segmentation g.png\n"
                     "undo\nsave-recolored u.png\nredo\nsave-recolored re.png\n"
                     "edit 99 hue +1\npalette tolerance -1\nsave-recolored same.png\n"
                     "transfer ref.png\nsave-recolored like.png\ntransfer no-such.png\n"
                     "save-recolored like2.png\ntransfer off\nsave-recolored back.png\n"
                     "report rep.json\nquit\n");
    const auto r = run_studio(dir.path(), {pic, "--script", "run.txt"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("run.txt:15:"), std::string::npos) << "edit 99: " << r.err;
    EXPECT_NE(r.err.find("prototype 99 does not exist"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("run.txt:16:"), std::string::npos) << "tolerance -1: " << r.err;
    EXPECT_NE(r.err.find("run.txt:20:"), std::string::npos) << "no-such.png: " << r.err;
    const std::string d = dir.path().string() + "/";
    cli({"palette", pic, "--max-colors", "5", "-o", d + "cp.json", "--swatch", d + "cs.svg",
         "--segmentation", d + "cg.png"});
    cli({"palette", pic, "--max-colors", "5", "-o", d + "cp.gpl"});
    cli({"recolor", pic, "--max-colors", "5", "--edit", "1:hue=+40", "--edit", "2:lightness=+10",
         "-o", d + "cr.png", "--target-palette", d + "ct.json"});
    cli({"recolor", pic, "--max-colors", "5", "--edit", "1:hue=+40", "-o", d + "cu.png"});
    cli({"recolor", pic, "--max-colors", "5", "--like", ref, "-o", d + "cl.png"});
    cli({"recolor", pic, "--max-colors", "5", "--edit", "1:hue=+0", "-o", d + "c0.png"});
    EXPECT_TRUE(same_bytes(dir / "p.json", dir / "cp.json"));
    EXPECT_TRUE(same_bytes(dir / "p.gpl", dir / "cp.gpl"));
    EXPECT_TRUE(same_bytes(dir / "s.svg", dir / "cs.svg"));
    EXPECT_TRUE(same_bytes(dir / "g.png", dir / "cg.png"));
    EXPECT_TRUE(same_bytes(dir / "r.png", dir / "cr.png"));
    EXPECT_TRUE(same_bytes(dir / "t.json", dir / "ct.json"));
    EXPECT_TRUE(same_bytes(dir / "one.png", dir / "cu.png"));
    EXPECT_TRUE(same_bytes(dir / "u.png", dir / "cu.png")) << "undo returns to one edit";
    EXPECT_TRUE(same_bytes(dir / "re.png", dir / "r.png")) << "redo returns to both";
    EXPECT_TRUE(same_bytes(dir / "same.png", dir / "r.png")) << "a refused action changed it";
    EXPECT_TRUE(same_bytes(dir / "like.png", dir / "cl.png"));
    EXPECT_TRUE(same_bytes(dir / "like2.png", dir / "cl.png")) << "a refused transfer changed it";
    EXPECT_TRUE(same_bytes(dir / "back.png", dir / "r.png")) << "transfer off: the edits again";
    EXPECT_FALSE(same_bytes(dir / "r.png", dir / "c0.png")) << "the edits changed nothing";
    const auto rep = nlohmann::json::parse(test::read_text(dir / "rep.json"));
    EXPECT_EQ(rep["prototypes"], 5);
    EXPECT_EQ(rep["edits"].size(), 2u);
}

// The pattern tool: a region with a hole, a path and a rectangle filled as depict synth fills
// them; the analysis as depict analyze draws it; a reference drawn by hand analysed like the
// same strokes in a file; undo/redo exact; refused changes warn and change nothing.
TEST(Studio, PatternSessionSavesWhatTheBatchVerbsWrite) {
    REQUIRE_XVFB();
    TempDir dir;
    std::string ref =
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"150\" "
        "viewBox=\"0 0 200 150\">\n";
    for (int y = 10; y < 140; y += 20)
        for (int x = 10; x < 190; x += 20)
            ref += "<path d=\"M " + std::to_string(x) + " " + std::to_string(y) + " L " +
                   std::to_string(x + 8) + " " + std::to_string(y + 3) +
                   "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n";
    test::write_text(dir / "ref.svg", ref + "</svg>\n");
    const std::string head =
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"150\" "
        "viewBox=\"0 0 200 150\">\n<path d=\"";
    test::write_text(dir / "region.svg", head +
                                             "M 10 10 L 190 10 L 190 140 L 10 140 Z M 70 50 L 130 "
                                             "50 L 130 100 L 70 100 Z\" fill=\"none\" "
                                             "stroke=\"#000000\"/>\n</svg>\n");
    test::write_text(dir / "path.svg", head +
                                           "M 10 120 L 100 30 L 190 120\" fill=\"none\" "
                                           "stroke=\"#000000\"/>\n</svg>\n");
    test::write_text(
        dir / "run.txt",
        "reference ref.svg\npattern scale 6\npattern seed 3\n"
        "region 10,10 190,10 190,140 10,140\nregion 70,50 130,50 130,100 70,100\n"
        "save-pattern region.out.svg\nsave-analysis analysis.svg\n"
        "pattern variation 0.4\nsave-pattern varied.svg\nundo\nsave-pattern undone.svg\n"
        "redo\nsave-pattern redone.svg\nundo\n"
        "region 0,0 50,50 100,100\npattern rings 9\nsave-pattern same.svg\n"
        "path 10,120 100,30 190,120\npattern orient on\nsave-pattern path.out.svg\n"
        "rect 300x120\nsave-pattern rect.out.svg\nsave-pattern-report r.json\n"
        "quit\n");
    const auto r =
        run_studio(dir.path(), {"builtin:sphere", "--size", "64x48", "--script", "run.txt"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("run.txt:15:"), std::string::npos) << "a flat ring: " << r.err;
    EXPECT_NE(r.err.find("run.txt:16:"), std::string::npos) << "rings 9: " << r.err;
    auto cli = [&](std::vector<std::string> args) {
        for (auto& a : args)
            if (a.find(".svg") != std::string::npos) a = (dir / a).string();
        args.push_back("-q");
        const auto c = test::run_cli(args);
        ASSERT_EQ(c.code, 0) << c.err;
    };
    cli({"synth", "ref.svg", "-e", "6", "--seed", "3", "--region", "region.svg", "-o", "c1.svg"});
    cli({"synth", "ref.svg", "-e", "6", "--seed", "3", "--region", "region.svg", "--variation",
         "0.4", "-o", "c2.svg"});
    cli({"synth", "ref.svg", "-e", "6", "--seed", "3", "--path", "path.svg", "--orient", "-o",
         "c3.svg"});
    cli({"synth", "ref.svg", "-e", "6", "--seed", "3", "--rect", "300x120", "--orient", "-o",
         "c4.svg"});
    cli({"analyze", "ref.svg", "-e", "6", "-o", "ca.svg"});
    EXPECT_TRUE(same_bytes(dir / "region.out.svg", dir / "c1.svg"));
    EXPECT_TRUE(same_bytes(dir / "analysis.svg", dir / "ca.svg"));
    EXPECT_TRUE(same_bytes(dir / "varied.svg", dir / "c2.svg"));
    EXPECT_FALSE(same_bytes(dir / "varied.svg", dir / "c1.svg")) << "variation did nothing";
    EXPECT_TRUE(same_bytes(dir / "undone.svg", dir / "c1.svg"));
    EXPECT_TRUE(same_bytes(dir / "redone.svg", dir / "c2.svg"));
    EXPECT_TRUE(same_bytes(dir / "same.svg", dir / "c1.svg")) << "a refused change changed it";
    EXPECT_TRUE(same_bytes(dir / "path.out.svg", dir / "c3.svg"));
    EXPECT_TRUE(same_bytes(dir / "rect.out.svg", dir / "c4.svg"));
    const auto rep = nlohmann::json::parse(test::read_text(dir / "r.json"));
    EXPECT_EQ(rep["analysis"]["elements"].size(), 63u);
    EXPECT_EQ(rep["parameters"]["orient"], true);

    // A reference drawn by hand: analysed as the same strokes saved to a file.
    const auto h = run_studio(dir.path(), {"builtin:sphere", "--size", "64x48", "--exec",
                                           "mode pattern; ref-stroke 10,10 30,12 50,10; ref-stroke "
                                           "10,30 30,32 50,30; ref-stroke 10,50 30,52 50,50; "
                                           "pattern scale 5; save-reference hand.svg; "
                                           "save-analysis hand_a.svg; quit"});
    ASSERT_EQ(h.code, 0) << h.err;
    cli({"analyze", "hand.svg", "-e", "5", "-o", "hand_c.svg"});
    EXPECT_TRUE(same_bytes(dir / "hand_a.svg", dir / "hand_c.svg"));
}

TEST(Studio, BadInputsEndWithExit2BeforeAnyWindow) {
    REQUIRE_STUDIO();
    TempDir dir;
    // No display is needed to refuse these: they are checked before the window opens.
    auto r = run_studio(dir.path(), {"/no/such/mesh.obj"}, false);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("/no/such/mesh.obj"), std::string::npos) << r.err;
    r = run_studio(dir.path(), {"builtin:sphere", "--style", "no-such-style"}, false);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no-such-style"), std::string::npos) << r.err;
    test::write_text(dir / "bad.txt", "screenshot a.png\n\n# fine so far\nzoom-in 3\nquit\n");
    r = run_studio(dir.path(), {"builtin:sphere", "--script", "bad.txt"}, false);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("bad.txt:4:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown command"), std::string::npos) << r.err;
    r = run_studio(dir.path(), {"builtin:sphere", "--exec", "frame 1; wait-frames x"}, false);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--exec:2:"), std::string::npos) << r.err;
    r = run_studio(dir.path(), {"builtin:sphere", "--size", "0x10"}, false);
    EXPECT_EQ(r.code, 2);
    test::write_text(dir / "junk.png", "not a picture");
    r = run_studio(dir.path(), {"junk.png"}, false);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("junk.png"), std::string::npos) << r.err;
    fs::remove(dir / "junk.png");
    r = run_studio(dir.path(), {"builtin:sphere", "--exec", "palette-view nowhere"}, false);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("palette-view"), std::string::npos) << r.err;
    EXPECT_EQ(test::count_files(dir.path()), 3) << "only the two logs and bad.txt";
    // No display at all: a clear error, not a crash.
    r = run_studio(dir.path(), {"builtin:sphere", "--exec", "quit"}, false);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("needs a display"), std::string::npos) << r.err;
}

TEST(Studio, CommandsThatFailAtRunTimeNameTheirLine) {
    REQUIRE_XVFB();
    TempDir dir;
    auto r = run_studio(dir.path(), {"builtin:sphere", "--size", "32x24", "--exec",
                                     "screenshot no/such/folder/a.png; quit"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no/such/folder"), std::string::npos) << r.err;
    r = run_studio(dir.path(), {"builtin:sphere", "--size", "32x24", "--exec", "frame 5; quit"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--exec:1: frame 5"), std::string::npos) << r.err;
    r = run_studio(dir.path(),
                   {"builtin:sphere", "--size", "32x24", "--exec", "camera spin:3; quit"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--exec:1"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace depict
