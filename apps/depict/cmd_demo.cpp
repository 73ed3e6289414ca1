// depict demo -o DIR: the gallery. Every capability adds a section: an index.html with the
// pictures and, under each, the exact command line that made it (the demo runs those very
// command lines through the same parser as the shell would).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <tuple>

#include "cli.h"
#include "depict/color/difference.h"
#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/core/progress.h"
#include "depict/core/rng.h"
#include "depict/image/io.h"
#include "depict/render/toon/toon_texture.h"
#include "depict/scene/style.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct DemoOptions {
    std::string output = "out/gallery";
    std::string size = "640x480";
    std::string data;  // test-data cache
};

struct Item {
    std::string title, image, command, note;
    std::vector<std::string> frames;  //!< an animation: the image cycles through these
};
struct Section {
    std::string id, title, intro;
    std::vector<Item> items;
    std::string html;  // extra content (tables)
};

std::string html_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&':
                o += "&amp;";
                break;
            case '<':
                o += "&lt;";
                break;
            case '>':
                o += "&gt;";
                break;
            case '"':
                o += "&quot;";
                break;
            default:
                o += c;
        }
    }
    return o;
}

fs::path default_data_dir(const std::string& given) {
    if (!given.empty()) return given;
    if (const char* e = std::getenv("DEPICT_TEST_DATA")) return e;
    if (const char* h = std::getenv("HOME")) return fs::path(h) / ".cache/depict/test-data";
    return {};
}

// The first of `candidates` that exists, or "".
std::string first_existing(const std::vector<fs::path>& candidates) {
    for (const auto& c : candidates)
        if (!c.empty() && fs::is_regular_file(c)) return c.string();
    return "";
}

void write_text(const fs::path& p, const std::string& s) { write_file_atomic(p, s); }

std::string page(const std::vector<Section>& sections, double seconds) {
    std::string h = R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>depict gallery</title>
<style>
body{font:15px/1.45 system-ui,sans-serif;margin:0;background:#f4f3ef;color:#222}
header{background:#1f2433;color:#eee;padding:18px 32px}header h1{margin:0;font-size:24px}
main{padding:8px 32px 40px}section{margin-top:28px}h2{border-bottom:2px solid #ccc;padding-bottom:4px}
.grid{display:flex;flex-wrap:wrap;gap:18px}.card{background:#fff;border-radius:8px;padding:10px;
box-shadow:0 1px 3px rgba(0,0,0,.15);width:340px}.card img{width:100%;border-radius:4px;
background:repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px}
.card h3{font-size:15px;margin:8px 0 4px}code{display:block;font-size:12px;background:#f0f0f0;
padding:6px;border-radius:4px;white-space:pre-wrap;word-break:break-all}
table{border-collapse:collapse;background:#fff}td,th{border:1px solid #ddd;padding:4px 8px;
font-size:13px;text-align:right}.sw{width:36px;height:22px;display:inline-block;border:1px solid #999;vertical-align:middle}
nav a{color:#9cf;margin-right:14px}
</style></head><body>
<header><h1>depict gallery</h1><nav>)";
    for (const auto& s : sections)
        h += "<a href=\"#" + s.id + "\">" + html_escape(s.title) + "</a>";
    h += "</nav></header><main>\n";
    for (const auto& s : sections) {
        h += "<section id=\"" + s.id + "\"><h2>" + html_escape(s.title) + "</h2><p>" + s.intro +
             "</p>\n";
        if (!s.items.empty()) {
            h += "<div class=\"grid\">\n";
            for (const auto& it : s.items) {
                std::string frames;
                for (const auto& f : it.frames) frames += (frames.empty() ? "" : "|") + f;
                h += "<div class=\"card\"><a href=\"" + html_escape(it.image) + "\"><img src=\"" +
                     html_escape(it.image) + "\" alt=\"" + html_escape(it.title) + "\"" +
                     (frames.empty()
                          ? ""
                          : " class=\"anim\" data-frames=\"" + html_escape(frames) + "\"") +
                     "></a><h3>" + html_escape(it.title) + "</h3>";
                if (!it.note.empty()) h += "<p>" + html_escape(it.note) + "</p>";
                h += "<code>" + html_escape(it.command) + "</code></div>\n";
            }
            h += "</div>\n";
        }
        h += s.html + "</section>\n";
    }
    h += fmt::format("<p style=\"color:#777;margin-top:30px\">Made by depict {} in {:.1f} s.</p>",
                     DEPICT_VERSION, seconds);
    // Animations: each cycles through its frames (no script: the first frame stays).
    h += "<script>document.querySelectorAll('img.anim').forEach(function(im){"
         "var f=im.dataset.frames.split('|'),i=0;f.forEach(function(s){new Image().src=s;});"
         "setInterval(function(){i=(i+1)%f.length;im.src=f[i];},400);});</script>\n";
    h += "</main></body></html>\n";
    return h;
}

// The studio's own screenshots (`screenshot F ui`). It needs a display: the one there is, or a
// virtual one from xvfb-run; with neither, the section says so and shows nothing.
Section studio_section(const fs::path& dir, const std::string& mesh) {
    Section s{"studio",
              "The studio: styles designed live",
              "<code style=\"display:inline\">depict studio</code> draws with every renderer in "
              "one window; the panel is generated from the style schema, the style file is "
              "hot-reloaded, and every action is a script command (docs/studio.md). These are "
              "its own screenshots, panel included, taken under a virtual X server; the picture in "
              "each is byte for byte what depict render writes for the same style and frame.",
              {},
              ""};
    std::string prefix;
    if (!std::getenv("DISPLAY")) {
        if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
            s.intro += " <i>Not shown here: this machine has no display and no xvfb-run.</i>";
            return s;
        }
        prefix = "xvfb-run -a -s '-screen 0 1600x1000x24' ";
    }
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return s;
    const std::vector<std::tuple<std::string, std::string, std::string>> shots = {
        {"xtoon-dof-blur", "X-Toon depth of field: the detail map's group open", "frame 3"},
        {"painterly-layers", "Painterly, two layers, frame 3 of an orbit: strokes ageing",
         "frame 3"},
        {"halftone", "Dynamic halftone, the pattern's group open", "frame 3"},
        {"", "The canvas: the torus's lines sent from the 3D view, simplified at ε = 4",
         "send-lines silhouette,crease,suggestive; epsilon 4"}};
    for (const auto& [style, title, before] : shots) {
        const std::string image = "studio_" + (style.empty() ? "canvas" : style) + ".png";
        const std::vector<std::string> args = {
            "studio", mesh, "--style", style.empty() ? "toon" : style, "--size", "640x480",
            "--window", style.empty() ? "1200x640" : "1040x720", "--frames", "8", "--camera-path",
            "orbit:60", "--quiet", "--exec",
            // The figures (frame times) are left out: the gallery's bytes do not depend on the
            // machine's speed.
            before + "; show figures off; screenshot " + (dir / image).string() + " ui; quit"};
        std::string cmd = prefix + shell_quote(self.string());
        for (const auto& a : args) cmd += " " + shell_quote(a);
        if (std::system((cmd + " >/dev/null 2>&1").c_str()) != 0 || !fs::exists(dir / image)) {
            log::warn("demo: the studio could not take its screenshot of {}", style);
            continue;
        }
        std::vector<std::string> shown = args;
        shown.back() = before + "; show figures off; screenshot " + image + " ui; quit";
        s.items.push_back({title, image, command_line(shown), "", {}});
    }
    // The 2D tools, each on an input of the gallery's, driven by script commands.
    auto tool_shot = [&](const std::string& input, const std::string& steps,
                         const std::string& image, const std::string& title) {
        const std::vector<std::string> args = {
            "studio",
            (dir / input).string(),
            "--window",
            "1200x560",
            "--quiet",
            "--exec",
            steps + "; show figures off; screenshot " + (dir / image).string() + " ui; quit"};
        std::string cmd = prefix + shell_quote(self.string());
        for (const auto& a : args) cmd += " " + shell_quote(a);
        if (std::system((cmd + " >/dev/null 2>&1").c_str()) != 0 || !fs::exists(dir / image)) {
            log::warn("demo: the studio could not take its screenshot {}", image);
            return;
        }
        std::vector<std::string> shown = args;
        shown[1] = input;
        shown.back() = steps + "; show figures off; screenshot " + image + " ui; quit";
        s.items.push_back({title, image, command_line(shown), "", {}});
    };
    // The pattern tool on the hatching reference the patterns section made: a region with a
    // diamond hole filled by synthesis.
    if (fs::exists(dir / "patterns/hatching.svg"))
        tool_shot("patterns/hatching.svg",
                  "mode pattern; pattern scale 3; pattern rings 3; region 5,5 135,5 135,125 5,125; "
                  "region 70,30 110,65 70,100 30,65",
                  "studio_pattern.png",
                  "The pattern tool: the hatching's elements, a region with a hole filled like it");
    // The palette tool on a rendering made here.
    const std::string input = "studio_palette_input.png";
    if (run({"render", "builtin:pair", "--style", "warm", "--size", "480x360", "-o",
             (dir / input).string(), "--quiet"}) == 0)
        tool_shot(input, "palette max-colors 5; edit 1 hue +160; edit 2 chroma 1.5",
                  "studio_palette.png",
                  "The palette tool: a rendering's palette edited, recoloured live");
    return s;
}

// Shards of a sequence (docs/scale.md): a painterly orbit rendered whole and in three shards,
// the second from the first's checkpoint, the third replayed from frame 0; the frames compared
// byte for byte.
Section scale_section(const fs::path& dir) {
    Section s{"scale",
              "Shards of a sequence, for many machines",
              "A painterly animation carries state from frame to frame (strokes age in and out), "
              "yet each shard of frames is byte for byte the same frames of one run: the state "
              "before it is replayed without drawing, or loaded from a checkpoint "
              "(docs/scale.md; <code style=\"display:inline\">depict batch</code> runs the "
              "shards on a Dask cluster).",
              {},
              ""};
    const fs::path d = dir / "scale";
    std::error_code ec;
    fs::remove_all(d, ec);
    fs::create_directories(d / "one", ec);
    fs::create_directories(d / "shards", ec);
    const std::vector<std::string> shot = {
        "render",  "builtin:torus", "--style", "painterly",     "--size",
        "320x240", "--frames",      "12",      "--camera-path", "orbit:90+dolly:0.7"};
    auto with = [&](const std::string& out, std::vector<std::string> extra) {
        std::vector<std::string> a = shot;
        a.push_back("-o");
        a.push_back(out);
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    const std::string one = (d / "one/f.png").string(), part = (d / "shards/f.png").string(),
                      state = (d / "shards/s4.state").string();
    const std::vector<std::vector<std::string>> shards = {
        with(part, {"--frame-range", "0:3", "--save-state", state}),
        with(part, {"--frame-range", "4:7", "--load-state", state}),
        with(part, {"--frame-range", "8:11"})};
    bool ok = run(with(one, {"--quiet"})) == 0;
    for (auto a : shards) {
        a.push_back("--quiet");
        ok = ok && run(a) == 0;
    }
    if (!ok) {
        log::warn("demo: the sharded sequence could not be rendered");
        return s;
    }
    int same = 0;
    std::vector<std::string> frames;
    for (int i = 0; i < 12; ++i) {
        const std::string f = fmt::format("f_{:04d}.png", i);
        same += read_file(d / "one" / f) == read_file(d / "shards" / f) ? 1 : 0;
        frames.push_back("scale/shards/" + f);
    }
    std::string commands;
    for (auto a : shards) {
        for (auto& x : a)  // the gallery's folder left out of the command shown
            if (x.rfind(d.string(), 0) == 0) x = x.substr(d.string().size() + 1);
        commands += (commands.empty() ? "" : "\n") + command_line(a);
    }
    s.items.push_back({"Frames 0–11 in three shards", frames.front(), commands,
                       fmt::format("{} of 12 frames byte-identical to one run of all 12.", same),
                       frames});
    return s;
}

// Pictures made from Python (python/examples/gallery.py through the package of this build):
// each card shows the Python code that made it. Without the package, the section says so.
Section python_section(const fs::path& dir) {
    Section s{"python",
              "From Python",
              "The same engine through <code style=\"display:inline\">import depict</code> "
              "(docs/python.md): styles as dicts, numpy arrays in and out. Each picture was made "
              "by the code under it (python/examples/gallery.py).",
              {},
              ""};
#if defined(DEPICT_PYTHON_EXECUTABLE) && defined(DEPICT_PYTHON_DIR)
    const fs::path script = fs::path(DEPICT_SOURCE_DIR) / "python/examples/gallery.py";
    if (!fs::exists(fs::path(DEPICT_PYTHON_DIR) / "depict") || !fs::exists(script)) {
        s.intro += " <i>Not shown here: the Python package was not built.</i>";
        return s;
    }
    const fs::path listing = dir / "python_gallery.json";
    const std::string cmd = "PYTHONPATH=" + shell_quote(DEPICT_PYTHON_DIR) + " " +
                            shell_quote(DEPICT_PYTHON_EXECUTABLE) + " " +
                            shell_quote(script.string()) + " " + shell_quote(dir.string()) + " > " +
                            shell_quote(listing.string()) + " 2>/dev/null";
    nlohmann::json items;
    try {
        if (std::system(cmd.c_str()) != 0) throw InputError("the gallery script failed");
        items = nlohmann::json::parse(read_file(listing));
        for (const auto& it : items)
            s.items.push_back({it.at("title").get<std::string>(),
                               it.at("image").get<std::string>(),
                               it.at("code").get<std::string>(),
                               "",
                               {}});
    } catch (const std::exception& e) {
        log::warn("demo: the Python section could not be made ({})", e.what());
        s.intro += " <i>Not shown here: python/examples/gallery.py failed on this machine.</i>";
    }
    std::error_code ec;
    fs::remove(listing, ec);
#else
    (void)dir;
    s.intro += " <i>Not shown here: this depict was built without the Python package.</i>";
#endif
    return s;
}

// Colour-difference table: Sharma, Wu & Dalal (2005) pairs and a few sRGB pairs, every metric.
Section color_section() {
    Section s{"color",
              "Colour differences",
              "The same pairs under every metric depict implements. The first rows are pairs of "
              "the CIEDE2000 test set of Sharma, Wu &amp; Dalal (2005); the command under the "
              "table reproduces any cell.",
              {},
              ""};
    struct Pair {
        color::dvec3 a, b;
    };
    std::vector<Pair> pairs = {
        {{50, 2.6772, -79.7751}, {50, 0, -82.7485}},
        {{50, 0, 0}, {50, -1, 2}},
        {{50, 2.5, 0}, {73, 25, -18}},
        {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}},
        {{22.7233, 20.0904, -46.694}, {23.0331, 14.973, -42.5619}},
    };
    for (auto [x, y] : {std::pair{"#ff0000", "#ee1111"},
                        {"#3060c0", "#3565c0"},
                        {"#808080", "#8a8a8a"},
                        {"#ffd700", "#ffc700"}})
        pairs.push_back(
            {color::srgb_to_lab(color::parse_hex(x)), color::srgb_to_lab(color::parse_hex(y))});
    std::string t = "<table><tr><th>colour 1 (L a b)</th><th></th><th>colour 2</th><th></th>";
    const color::Metric metrics[] = {color::Metric::Cie76, color::Metric::Cie94,
                                     color::Metric::Ciede2000, color::Metric::Din99,
                                     color::Metric::Din99o};
    for (auto m : metrics) t += "<th>ΔE " + color::metric_name(m) + "</th>";
    t += "</tr>\n";
    for (const auto& p : pairs) {
        auto lab = [](const color::dvec3& c) {
            return fmt::format("{:.4f} {:.4f} {:.4f}", c.x, c.y, c.z);
        };
        t += "<tr><td>" + lab(p.a) + "</td><td><span class=\"sw\" style=\"background:" +
             color::to_hex(color::lab_to_srgb(p.a)) + "\"></span></td><td>" + lab(p.b) +
             "</td><td><span class=\"sw\" style=\"background:" +
             color::to_hex(color::lab_to_srgb(p.b)) + "\"></span></td>";
        for (auto m : metrics) t += fmt::format("<td>{:.4f}</td>", color::delta_e(m, p.a, p.b));
        t += "</tr>\n";
    }
    t += "</table>\n<code>depict color delta --metric ciede2000 50 2.6772 -79.7751 50 0 -82.7485\n"
         "depict color delta --metric din99o '#ff0000' '#ee1111'\n"
         "depict color convert --from srgb --to lab '#3060c0'</code>\n";
    s.html = t;
    return s;
}

// "Sliding per frame, mean pixels, tracked / screen-fixed: …" from a render --report.
// A render --report, or null when it cannot be read (the note then goes without it).
nlohmann::json read_report(const std::string& report) {
    try {
        return nlohmann::json::parse(read_file(report));
    } catch (const std::exception&) {
        return nullptr;
    }
}

std::string sliding_summary(const std::string& report) {
    const nlohmann::json j = read_report(report);
    if (j.is_null()) return "";
    std::string out =
        " Sliding per frame (mean pixels, over the parts when there are many; pattern as "
        "tracked / fixed on the screen):";
    for (const auto& f : j["frames"]) {
        if (f["objects"].size() <= 3) {
            // A few objects: each on its own (named when there are several).
            const bool named = f["objects"].size() > 1;
            out += fmt::format(" {}:", f["frame"].get<int>());
            for (const auto& o : f["objects"])
                out += fmt::format(
                    " {}{:.1f} / {:.1f}", named ? o.value("name", std::string("object")) + " " : "",
                    o["tracked"]["mean"].get<double>(), o["shower_door"]["mean"].get<double>());
            out += ";";
            continue;
        }
        double tracked = 0, screen = 0;
        int n = 0;
        for (const auto& o : f["objects"]) {
            if (o["tracked"]["samples"].get<int>() == 0) continue;
            tracked += o["tracked"]["mean"].get<double>();
            screen += o["shower_door"]["mean"].get<double>();
            ++n;
        }
        if (n > 0)
            out += fmt::format(" {}: {:.1f} / {:.1f};", f["frame"].get<int>(), tracked / n,
                               screen / n);
    }
    return out;
}

// A painterly --report in a sentence: strokes per frame, those appearing and disappearing.
std::string stroke_summary(const std::string& report) {
    const nlohmann::json j = read_report(report);
    if (j.is_null()) return "";
    std::string out = " Strokes per frame (drawn, +appearing, −disappearing):";
    for (const auto& f : j["frames"]) {
        std::size_t drawn = 0, in = 0, gone = 0;
        for (const auto& l : f["layers"]) {
            drawn += l["strokes"].get<std::size_t>();
            in += l["appeared"].get<std::size_t>();
            gone += l["disappeared"].get<std::size_t>();
        }
        out += fmt::format(" {}: {} +{} −{};", f["frame"].get<int>(), drawn, in, gone);
    }
    return out;
}

int run_demo(const DemoOptions& o, const Common& common) {
    auto t0 = std::chrono::steady_clock::now();
    parse_size(o.size);
    fs::path dir(o.output);
    std::error_code ec;
    fs::create_directories(dir / "render", ec);
    fs::create_directories(dir / "styles", ec);
    if (ec || !fs::is_directory(dir / "render"))
        throw InputError(o.output, 0, "cannot create the gallery folder: " + ec.message());

    const fs::path data = default_data_dir(o.data);
    std::string bunny = first_existing({data / "npm/bunny/index.js"});
    std::string wuson = first_existing({"/usr/share/assimp/models/PLY/Wuson.ply",
                                        data / "deb/usr/share/assimp/models/PLY/Wuson.ply"});
    std::string engine = first_existing(
        {"/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
         data /
             "deb/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"});
    if (bunny.empty())
        log::warn("the npm bunny is missing (run scripts/test-data.sh); using a built-in torus");
    if (wuson.empty()) log::warn("assimp-testmodels is missing; using a built-in sphere");
    if (bunny.empty()) bunny = "builtin:torus";
    if (wuson.empty()) wuson = "builtin:sphere";

    // The built-in presets, written out for reading and copying.
    for (const auto& [file, text] : scene::builtin_style_documents())
        write_text(dir / "styles" / file, text);

    struct Job {
        Job(std::size_t section_, std::string title_, std::string image_, std::string note_,
            std::vector<std::string> args_, int frames_ = 1)
            : section(section_),
              title(std::move(title_)),
              image(std::move(image_)),
              note(std::move(note_)),
              args(std::move(args_)),
              frames(frames_) {}
        std::size_t section;
        std::string title, image, note;
        std::vector<std::string> args;
        int frames = 1;
        bool shown = true;  // false: it writes an input of a later step
        std::vector<std::pair<std::string, std::string>> also;  // more (title, image) it writes
        std::string sliding_report;  // a render --report to summarise in the note
        std::string stroke_report;   // a painterly render --report to summarise in the note
    };
    std::vector<Section> sections = {
        {"toon",
         "Toon shading",
         "Classic toon shading (thesis ch. 2.1): the tone n·l, computed per fragment, indexes a "
         "1D toon texture. Lambert shading for comparison. Real models: the Stanford bunny (npm "
         "<i>bunny</i>) and models from Debian's <i>assimp-testmodels</i>.",
         {},
         ""},
        {"styles",
         "Style documents",
         "A style is a JSON document: ramp colours, thresholds, smoothness, lights, background. "
         "The built-in presets are written next to this page (<a href=\"styles/\">styles/</a>); "
         "<code style=\"display:inline\">--style FILE.json</code> takes your own.",
         {},
         ""},
        {"paths",
         "Camera paths",
         "Frames along a camera path (here an orbit with a rising elevation); the light follows "
         "the camera.",
         {},
         ""},
        {"xtoon-textures",
         "X-Toon: 2D toon textures",
         "X-Toon (thesis ch. 2) indexes a 2D texture by tone (across) and detail D (down: the top "
         "row is full detail). Each is built from a 1D ramp by operators applied down the detail "
         "axis, restricted to tone ranges (docs/xtoon.md); these reproduce the textures of "
         "Figs. 2.5-2.9.",
         {},
         ""},
        {"xtoon-depth",
         "X-Toon: levels of abstraction and aerial perspective (Figs. 2.5, 2.7)",
         "Detail from depth along the focal axis, D = 1 - log(z/zmin)/log(r), on the 200K-triangle "
         "terrain: receding shadows, then three aerial-perspective textures.",
         {},
         ""},
        {"xtoon-focus",
         "X-Toon: depth of field (Fig. 2.6)",
         "Detail from the distance to the surface under the image centre (two-sided formula), on "
         "assimp-testmodels' 2CylinderEngine.",
         {},
         ""},
        {"xtoon-orientation",
         "X-Toon: near-silhouette, fuzzy fading, back-lighting, highlights (Figs. 2.8, 2.9)",
         "Detail from orientation, D = |n·v|^r, and from the highlight term D = max(v·r, 0)^s with "
         "r "
         "the reflected light vector.",
         {},
         ""},
        {"xtoon-shape",
         "X-Toon: shape detail (Fig. 2.3)",
         "Shading from the normals of an abstracted shape, precomputed per vertex; positions do "
         "not "
         "move, so the silhouettes stay exact. Light at the camera.",
         {},
         ""},
        {"xtoon-more",
         "X-Toon: motion and layers (Fig. 2.4, future work)",
         "Coarser detail where the model moves faster on screen (pixels since the previous frame), "
         "and three layers composited in one pass.",
         {},
         ""},
        {"drawings",
         "Drawings",
         "Real hand-drawn sketches (shared/data/sketches, from the StrokeStrip study) rasterised "
         "with cairo, each stroke coloured by the curve its artist meant it to belong to (the "
         "ground-truth clusters that line-drawing simplification aims to recover). SVG drawings "
         "from Debian's <i>openclipart-svg</i> and the npm icon sets <i>lucide-static</i> and "
         "<i>feather-icons</i> read into strokes (curves flattened to 0.1 units) and drawn again; "
         "a sketch written with <code style=\"display:inline\">--width-style outline</code>, "
         "its strokes as filled outlines.",
         {},
         ""},
        {"lines",
         "Line drawings from meshes",
         "Silhouettes (zero crossings of n·v inside triangles), creases, borders and suggestive "
         "contours (zero crossings of radial curvature where its derivative toward the viewer is "
         "positive, from Rusinkiewicz's curvature estimator), hidden lines removed against a "
         "depth buffer, chained into strokes. Output is SVG (the cube and the engine, shown as is) "
         "or PNG rasterised with cairo.",
         {},
         ""},
        {"simplify",
         "Line-drawing simplification (thesis ch. 7)",
         "Lines that one line can represent at the scale ε are clustered (greedy merging of "
         "ε-lines over their hulls) and one new line is drawn per cluster. Clusters coloured "
         "(Fig. 7.1 left), the simplified drawing (line width from the hull), a level-of-detail "
         "series, over-sketching, and lines extracted from a 3D model simplified with two "
         "categories (silhouettes averaged at a larger ε, suggestive contours keep their "
         "longest line, Fig. 7.10).",
         {},
         ""},
        {"palette",
         "Colour palettes (thesis ch. 11)",
         "A palette is a few prototypes, each a Gaussian in DIN99b: mean-shift regions in the "
         "joint image–colour domain (σd = σr = 3), regions thinner than σd dropped, region modes "
         "merged by a colour-space mean shift at the tolerance t, then a PCA per prototype. For "
         "each picture: the picture, its swatch (each disc spans ±2σ along the prototype's two "
         "main axes, on L* = 50 grey, share bar below; Fig. 11.9b), the segmentation (every pixel "
         "painted with its prototype; Fig. 11.6b) and the scatter in the (a, b), (a, L) and (b, L) "
         "planes (pixels, dimmed outside the regions of interest; region modes as squares; "
         "prototypes as 2σ ellipses; Figs. 11.7–11.8). Then recolouring: a palette edited, and a "
         "palette transferred from another picture.",
         {},
         ""},
        {"patterns",
         "Stroke patterns by example (thesis ch. 8)",
         "A small reference pattern is analysed at a scale ε into elements (strokes seen as one "
         "feature: oriented boxes) and their neighbourhoods (Fig. 8.1b), then a path or a region "
         "of any size is filled: seeds by Lloyd relaxation, elements chosen by comparing "
         "neighbourhoods with the perceptual measures of ch. 8.2.1, optionally varied "
         "(ch. 8.2.3). Each reference is drawn first, then its results.",
         {},
         ""},
        {"dynamic",
         "Dynamic 2D patterns (thesis ch. 4)",
         "Halftone, hatching and paper in image space, in a pattern frame per object that "
         "follows the object: a least-squares similarity (Horn's symmetric scale) of a few "
         "hundred surface samples between frames, with the level-of-detail fold of the scale. "
         "Sequences: an orbit, a zoom (the dots keep their size: the LOD morph), and an engine "
         "of 33 objects, each with its own frame. The sliding reports (--report) measure, per "
         "frame, how far the pattern slides over the surface beside a screen-fixed pattern.",
         {},
         ""},
        {"painterly",
         "Painterly rendering (thesis ch. 3)",
         "Strokes anchored on particles of a per-object octree cut at k·ε each frame (the "
         "density follows the view), their colour and depth from G-buffers blurred at the "
         "painting scale ε, grown from the anchor until the colour (ΔE in Lab) or the depth "
         "changes too much, kept by a fuzzy visibility test, aged in and out, drawn back to "
         "front with a brush. The stroke reports (--report) count the strokes per frame and "
         "those appearing and disappearing. The variants' styles are in styles/.",
         {},
         ""},
    };
    std::vector<Job> jobs;
    auto out = [&](const std::string& name) { return (dir / "render" / name).string(); };
    auto render_job = [&](std::size_t sec, const std::string& title, const std::string& mesh,
                          const std::string& name, std::vector<std::string> extra,
                          const std::string& note = "", int frames = 1) {
        std::vector<std::string> args = {"render", mesh, "-o", out(name), "--size", o.size};
        args.insert(args.end(), extra.begin(), extra.end());
        jobs.push_back({sec, title, "render/" + name, note, args, frames});
    };
    render_job(0, "Bunny, toon", bunny, "bunny_toon.png", {"--style", "toon"});
    render_job(0, "Bunny, Lambert", bunny, "bunny_lambert.png", {"--style", "lambert"});
    render_job(0, "Wuson (PLY), toon", wuson, "wuson_toon.png",
               {"--style", "toon", "--view", "1,-0.3,0.2"});
    if (!engine.empty())
        render_job(0, "2CylinderEngine (glTF binary, 33 objects), toon", engine, "engine_toon.png",
                   {"--style", "toon", "--view", "-1,-0.6,-0.8", "--crease-angle", "40"});
    render_job(0, "Procedural terrain (200K triangles), toon", "builtin:terrain:317",
               "terrain_toon.png", {"--style", "toon", "--view", "0,-0.8,-1"});
    render_job(1, "warm: four hard bands", bunny, "bunny_warm.png", {"--style", "warm"});
    render_job(1, "soft: two tones, smooth step, transparent background", wuson, "wuson_soft.png",
               {"--style", "soft", "--view", "1,-0.3,0.2"});
    render_job(1, "ink: black and white", bunny, "bunny_ink.png", {"--style", "ink"});
    render_job(1, "warm on a torus", "builtin:torus", "torus_warm.png",
               {"--style", "warm", "--view", "0,-0.7,-1"});
    render_job(2, "Orbit", bunny, "orbit.png",
               {"--style", "toon", "--frames", "4", "--camera-path", "orbit:270,25"},
               "One command writes orbit_0000.png … orbit_0003.png.", 4);

    fs::create_directories(dir / "textures", ec);
    for (const auto& [file, text] : render::builtin_toon_texture_specs()) {
        std::string name = file.substr(0, file.size() - 5);
        std::vector<std::string> args = {"toon-texture", name, "-o",
                                         (dir / "textures" / (name + ".png")).string()};
        jobs.push_back({3, name, "textures/" + name + ".png", "", args, 1});
    }
    const std::string terrain = "builtin:terrain:317";
    for (const char* st :
         {"xtoon-loa", "xtoon-aerial-ramp", "xtoon-aerial-pink", "xtoon-aerial-fade"})
        render_job(4, st, terrain, std::string(st) + ".png",
                   {"--style", st, "--view", "0,-0.45,-1", "--fov", "30"});
    const std::string part = engine.empty() ? wuson : engine;
    for (const char* st : {"xtoon-dof-blur", "xtoon-dof-fade"})
        render_job(5, st, part, std::string(st) + ".png",
                   {"--style", st, "--view", "-1,-0.6,-0.8", "--crease-angle", "40"});
    for (const char* st :
         {"xtoon-silhouette", "xtoon-fuzzy", "xtoon-backlight", "xtoon-plastic", "xtoon-metal"})
        render_job(6, st, bunny, std::string(st) + ".png", {"--style", st});
    for (const char* st :
         {"xtoon-shade", "xtoon-smoothed", "xtoon-ellipsoid", "xtoon-cylinder", "xtoon-sphere"})
        render_job(7, st, wuson, std::string(st) + ".png", {"--style", st, "--view", "1,-0.3,0.2"});
    // The real sketches, when there: $DEPICT_SKETCHES, else shared/ beside the source tree.
    const char* sketches_env = std::getenv("DEPICT_SKETCHES");
    const fs::path sketches = sketches_env && *sketches_env
                                  ? fs::path(sketches_env)
                                  : fs::path(DEPICT_SOURCE_DIR) / "../shared/data/sketches";
    fs::create_directories(dir / "drawings", ec);
    for (const char* name : {"Bunny04", "hand1", "house", "Flower03"}) {
        fs::path scap = sketches / (std::string(name) + "_SA_cluster.scap");
        if (!fs::exists(scap)) continue;
        std::vector<std::string> args = {"draw",
                                         fs::weakly_canonical(scap).string(),
                                         "-o",
                                         (dir / "drawings" / (std::string(name) + ".png")).string(),
                                         "--color-by",
                                         "cluster",
                                         "--width-scale",
                                         "2"};
        jobs.push_back({9, name, "drawings/" + std::string(name) + ".png", "", args, 1});
    }
    const fs::path triplex = data / "deb/usr/share/hershey-fonts/rowmant.jhf";
    if (fs::exists(triplex))
        jobs.push_back({9,
                        "Hershey Roman triplex (hershey-fonts-data)",
                        "drawings/hershey.png",
                        "",
                        {"draw", triplex.string(), "--text", "depict: lines\nfrom Hershey fonts",
                         "--text-size", "48", "--width-scale", "1.5", "--color-by", "stroke", "-o",
                         (dir / "drawings/hershey.png").string()},
                        1});
    // SVG drawings, read and drawn again.
    const fs::path clip = data / "deb/usr/share/openclipart/svg";
    for (auto [title, rel, name] :
         {std::tuple{"openclipart: cavallo (horse)",
                     "animals/mammals/horses/cavallo_architetto_franc_02.svg", "horse"},
          std::tuple{"openclipart: Shelby Cobra blueprint",
                     "transportation/shelby_cobra_blueprint_i_01.svg", "shelby"}}) {
        const bool big = std::string(name) == "shelby";  // a 1467-unit canvas
        const fs::path f = clip / rel;
        if (!fs::exists(f)) continue;
        jobs.push_back(
            {9,
             title,
             "drawings/" + std::string(name) + ".png",
             "",
             {"draw", f.string(), "-o", (dir / "drawings" / (std::string(name) + ".png")).string(),
              "--size", big ? "800x800" : "415x354"},
             1});
    }
    for (auto [set, rel] : {std::pair{"lucide", "npm/lucide-static/icons/rabbit.svg"},
                            std::pair{"feather", "npm/feather-icons/dist/icons/feather.svg"}}) {
        const fs::path f = data / rel;
        if (!fs::exists(f)) continue;
        const std::string png = "drawings/" + std::string(set) + "_" + f.stem().string() + ".png";
        jobs.push_back({9,
                        std::string(set) + " icon: " + f.stem().string(),
                        png,
                        "",
                        {"draw", f.string(), "-o", (dir / png).string(), "--size", "240x240",
                         "--color-by", "stroke"},
                        1});
    }
    {
        const fs::path scap = sketches / "Bunny04_SA_cluster.scap";
        if (fs::exists(scap))
            jobs.push_back(
                {9,
                 "Bunny04 as SVG outlines",
                 "drawings/Bunny04_outline.svg",
                 "Open the SVG: each stroke is a filled outline.",
                 {"draw", fs::weakly_canonical(scap).string(), "-o",
                  (dir / "drawings/Bunny04_outline.svg").string(), "--width-style", "outline"},
                 1});
    }
    // Line drawings.
    fs::create_directories(dir / "lines", ec);
    auto lines_job = [&](const std::string& title, const std::string& mesh, const std::string& name,
                         std::vector<std::string> extra, const std::string& note = "") {
        std::vector<std::string> args = {"lines",  mesh,  "-o", (dir / "lines" / name).string(),
                                         "--size", o.size};
        args.insert(args.end(), extra.begin(), extra.end());
        jobs.push_back({10, title, "lines/" + name, note, args, 1});
    };
    lines_job("Bunny: silhouettes and suggestive contours", bunny, "bunny_lines.png",
              {"--kinds", "silhouette,suggestive"});
    const std::string dino =
        first_existing({data / "deb/usr/share/doc/opencv-doc/examples/surface_matching/data/"
                               "parasaurolophus_low_normals2.ply"});
    if (!dino.empty())
        lines_job("Parasaurolophus (opencv-doc, 55K triangles)", dino, "dino_lines.png",
                  {"--kinds", "silhouette,suggestive", "--view", "0.2,1,-0.35",
                   "--suggestive-threshold", "3"});
    lines_job("Wuson: all kinds", wuson, "wuson_lines.png", {"--view", "1,-0.3,0.2"});
    lines_job("Torus: suggestive contours continue the inner silhouette", "builtin:torus",
              "torus_lines.png", {"--view", "0,-0.7,-1"});
    lines_job("Cube, hidden lines kept (grey)", "builtin:cube", "cube_hidden.svg",
              {"--hidden", "keep", "--view", "-1,-0.8,-1.3"});
    if (!engine.empty())
        lines_job("2CylinderEngine: creases and silhouettes of 33 objects", engine,
                  "engine_lines.svg",
                  {"--view", "-1,-0.6,-0.8", "--kinds", "silhouette,crease,border"});

    // Simplification.
    fs::create_directories(dir / "simplify", ec);
    auto simplify_job = [&](const std::string& title, std::vector<std::string> args,
                            const std::string& image, const std::string& note = "",
                            int frames = 1) {
        jobs.push_back({11, title, "simplify/" + image, note, args, frames});
    };
    auto sp = [&](const std::string& name) { return (dir / "simplify" / name).string(); };
    const fs::path bunny_sketch = sketches / "Bunny04_SA_cluster.scap";
    if (fs::exists(bunny_sketch)) {
        const std::string in = fs::weakly_canonical(bunny_sketch).string();
        simplify_job("Bunny04: the 250 strokes drawn", {"draw", in, "-o", sp("bunny_input.png")},
                     "bunny_input.png");
        simplify_job("Clusters at ε = 10 (colour per cluster)",
                     {"simplify", in, "-o", sp("bunny_simplified.png"), "-e", "10", "--clusters",
                      sp("bunny_clusters.png"), "--width-from-hull"},
                     "bunny_clusters.png");
        jobs.back().also = {
            {"One line per cluster, as wide as its hull", "simplify/bunny_simplified.png"}};
        simplify_job("Level of detail: ε = 4, 8, 16, 32, each from the previous",
                     {"simplify", in, "-o", sp("bunny_lod.png"), "--lod", "4,8,16,32"},
                     "bunny_lod.png", "", 4);
    }
    const fs::path flower = sketches / "Flower03_SA_cluster.scap";
    if (fs::exists(flower)) {
        const std::string in = fs::weakly_canonical(flower).string();
        simplify_job("Flower03 simplified at ε = 8 (density reduction)",
                     {"simplify", in, "-o", sp("flower.png"), "-e", "8", "--strategy", "longest"},
                     "flower.png", "The longest line of each cluster.");
    }
    // Lines from a 3D model, simplified in two categories.
    lines_job("Bunny lines for simplification", bunny, "bunny_lines_for_simplify.svg",
              {"--kinds", "silhouette,suggestive"});
    jobs.back().shown = false;  // an input only
    // Over-sketching, a sequence (Fig. 7.12): the model's lines, then outlines re-drawn twice
    // (the silhouettes seen from a little to each side stand in for the user's strokes).
    lines_job("Over-sketching, start: the model's lines", bunny, "os_base.svg",
              {"--kinds", "silhouette,suggestive"});
    jobs.back().section = 11;
    lines_job("", bunny, "os_strokes1.svg", {"--kinds", "silhouette", "--view", "-0.31,-0.35,-1"});
    jobs.back().shown = false;
    lines_job("", bunny, "os_strokes2.svg", {"--kinds", "silhouette", "--view", "-0.39,-0.33,-1"});
    jobs.back().shown = false;
    const std::string ls = (dir / "lines").string();
    simplify_job("Over-sketching, step 1: new outline strokes merged at ε = 6",
                 {"oversketch", ls + "/os_base.svg", ls + "/os_strokes1.svg", "-o",
                  sp("os_step1.svg"), "-e", "6"},
                 "os_step1.svg");
    simplify_job("Over-sketching, step 2: more strokes, a larger ε = 10",
                 {"oversketch", sp("os_step1.svg"), ls + "/os_strokes2.svg", "-o",
                  sp("os_step2.svg"), "-e", "10"},
                 "os_step2.svg");
    simplify_job(
        "Bunny lines: silhouettes averaged at ε = 12, suggestive contours keep their longest at ε "
        "= 6",
        {"simplify", (dir / "lines" / "bunny_lines_for_simplify.svg").string(), "-o",
         sp("bunny3d.png"), "-e", "6", "--category-by", "nature", "--epsilon-for", "silhouette=12",
         "--strategy-for", "suggestive=longest"},
        "bunny3d.png");

    // Colour palettes: a painting, a gradient, a render, a photograph; then recolouring.
    fs::create_directories(dir / "palette", ec);
    auto pal = [&](const std::string& name) { return (dir / "palette" / name).string(); };
    {
        // A "metallic" gradient (Fig. 11.11): dark blue-grey through steel to warm highlights.
        const char* stops[] = {"#1b2330", "#4a5a70", "#9aa6b4", "#e8e4dc", "#b89a6a", "#5a4630"};
        image::Image g(480, 120);
        for (int x = 0; x < g.width(); ++x) {
            const double u = 5.0 * x / (g.width() - 1.0);
            const int k = std::min(4, static_cast<int>(u));
            const glm::dvec3 a = color::srgb_to_lab(color::parse_hex(stops[k]));
            const glm::dvec3 b = color::srgb_to_lab(color::parse_hex(stops[k + 1]));
            const glm::dvec3 lin = color::srgb_to_linear(glm::clamp(
                color::lab_to_srgb(glm::mix(a, b, u - k)), glm::dvec3(0), glm::dvec3(1)));
            for (int y = 0; y < g.height(); ++y) g.at(x, y) = glm::vec4(glm::vec3(lin), 1.0f);
        }
        image::write_png(pal("metallic.png"), g);
    }
    struct PalettePicture {
        std::string title, input, name;
        std::vector<std::string> extra;
    };
    std::vector<PalettePicture> pictures;
    const fs::path starry = data / "deb/usr/share/doc/opencv-doc/examples/data/starry_night.jpg";
    const fs::path coffee = data / "deb/usr/lib/python3/dist-packages/skimage/data/coffee.png";
    const fs::path astronaut =
        data / "deb/usr/lib/python3/dist-packages/skimage/data/astronaut.png";
    if (fs::exists(starry))
        pictures.push_back(
            {"A painting: The Starry Night (opencv-doc), σr = 6, t from 5 up to 24 prototypes",
             starry.string(),
             "starry",
             {"-t", "5", "--sigma-r", "6", "--max-colors", "24"}});
    pictures.push_back({"A gradient (the metallic ramp of Fig. 11.11), t = 5",
                        pal("metallic.png"),
                        "metallic",
                        {"-t", "5"}});
    pictures.push_back({"A render: the X-Toon plastic bunny of this gallery, t = 3",
                        out("xtoon-plastic.png"),
                        "render",
                        {"-t", "3"}});
    if (fs::exists(coffee))
        pictures.push_back({"A photograph: coffee (scikit-image), t = 4, at most 16 prototypes",
                            coffee.string(),
                            "coffee",
                            {"-t", "4", "--max-colors", "16"}});
    for (const auto& pic : pictures) {
        const std::string ext = fs::path(pic.input).extension().string();
        const std::string shown = "palette/" + pic.name + "_input" + ext;
        if (pic.name != "render" && pic.name != "metallic")
            fs::copy_file(pic.input, dir / shown, fs::copy_options::overwrite_existing, ec);
        std::vector<std::string> args = {"palette",
                                         pic.input,
                                         "-o",
                                         pal(pic.name + ".json"),
                                         "--swatch",
                                         pal(pic.name + "_swatch.png"),
                                         "--segmentation",
                                         pal(pic.name + "_segmentation.png"),
                                         "--scatter",
                                         pal(pic.name + "_scatter.png")};
        args.insert(args.end(), pic.extra.begin(), pic.extra.end());
        jobs.push_back({12, pic.title + ": swatch", "palette/" + pic.name + "_swatch.png",
                        "The palette itself: " + pic.name + ".json (also .gpl and .css with -o).",
                        args});
        auto& j = jobs.back();
        const std::string in_gallery = pic.name == "render"     ? "render/xtoon-plastic.png"
                                       : pic.name == "metallic" ? "palette/metallic.png"
                                                                : shown;
        j.also = {{pic.title + ": the picture", in_gallery},
                  {pic.title + ": segmentation", "palette/" + pic.name + "_segmentation.png"},
                  {pic.title + ": scatter", "palette/" + pic.name + "_scatter.png"}};
    }
    if (fs::exists(coffee) && fs::exists(starry)) {
        jobs.push_back({12,
                        "Recolouring: coffee with the palette of The Starry Night",
                        "palette/coffee_like_starry.png",
                        "Prototypes paired by lightness rank and share, each Gaussian carried onto "
                        "its partner by the Monge–Kantorovich map.",
                        {"recolor", coffee.string(), "--like", starry.string(), "-o",
                         pal("coffee_like_starry.png"), "-t", "4", "--max-colors", "16"}});
    }
    if (fs::exists(astronaut))
        jobs.push_back({12,
                        "Recolouring: the astronaut's orange prototypes turned 150° in hue",
                        "palette/astronaut_edit.png",
                        "Every prototype named orange moves and rotates its axes; soft "
                        "association keeps the shading.",
                        {"recolor", astronaut.string(), "--edit", "orange:hue=150", "-o",
                         pal("astronaut_edit.png"), "-t", "4", "--max-colors", "24"}});

    // Stroke patterns: references made here, drawn, analysed and synthesised.
    fs::create_directories(dir / "patterns", ec);
    auto pat = [&](const std::string& name) { return (dir / "patterns" / name).string(); };
    {
        auto line = [](double x0, double y0, double x1, double y1, const char* col, double w) {
            return fmt::format(
                "<path d=\"M{:.2f},{:.2f} L{:.2f},{:.2f}\" stroke=\"{}\" "
                "stroke-width=\"{}\" stroke-linecap=\"round\" fill=\"none\"/>\n",
                x0, y0, x1, y1, col, w);
        };
        Rng rng(5);
        // 2D: sketchy hatches in two colours on a jittered lattice, each hatch drawn twice.
        std::string h =
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"140\" height=\"130\" viewBox=\"0 0 "
            "140 130\">\n";
        for (int y = 0; y < 7; ++y)
            for (int x = 0; x < 7; ++x) {
                const double cx = 12 + x * 18 + (y % 2) * 9 + rng.uniform(-2, 2);
                const double cy = 10 + y * 16 + rng.uniform(-2, 2);
                const double a = 0.9 + rng.uniform(-0.15, 0.15), len = 12 + rng.uniform(-2, 2);
                const char* col = (x + y) % 3 == 0 ? "#2850b0" : "#b03a28";
                for (int k = 0; k < 2; ++k) {
                    const double off = k * 1.2, da = rng.uniform(-0.05, 0.05);
                    h += line(cx - 0.5 * len * std::cos(a + da) + off,
                              cy - 0.5 * len * std::sin(a + da),
                              cx + 0.5 * len * std::cos(a + da) + off,
                              cy + 0.5 * len * std::sin(a + da), col, 1.3);
                }
            }
        write_text(dir / "patterns/hatching.svg", h + "</svg>\n");
        // 1D: hatches turning and growing along a line (Figs. 8.6c–d).
        std::string g =
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"420\" height=\"70\" viewBox=\"0 0 "
            "420 70\">\n";
        for (int i = 0; i < 30; ++i) {
            const double a = (60 + 2.0 * i) * M_PI / 180, len = 14 + 0.5 * i, cx = 12 + 13.5 * i;
            g += line(cx - 0.5 * len * std::cos(a), 35 - 0.5 * len * std::sin(a),
                      cx + 0.5 * len * std::cos(a), 35 + 0.5 * len * std::sin(a), "#202020", 1.4);
        }
        write_text(dir / "patterns/gradient.svg", g + "</svg>\n");
        // 1D: brush strokes of alternating colours (Fig. 8.6f).
        std::string c =
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"300\" height=\"60\" viewBox=\"0 0 "
            "300 60\">\n";
        for (int i = 0; i < 20; ++i)
            c += line(10 + 14.0 * i, 15 + rng.uniform(-2, 2), 14 + 14.0 * i,
                      45 + rng.uniform(-2, 2), i % 2 ? "#d08020" : "#3070a0", 4);
        write_text(dir / "patterns/alternating.svg", c + "</svg>\n");
        write_text(dir / "patterns/path.svg",
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"260\" "
                   "viewBox=\"0 0 640 260\">"
                   "<path d=\"M20,220 C160,-40 300,260 440,60 S600,120 620,200\" stroke=\"#000\" "
                   "fill=\"none\"/></svg>\n");
        write_text(
            dir / "patterns/region.svg",
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"480\" height=\"360\" viewBox=\"0 0 "
            "480 360\">"
            "<path fill-rule=\"evenodd\" fill=\"#ccc\" d=\"M240,10 C420,10 470,160 470,190 "
            "C470,330 330,350 240,350 "
            "C110,350 10,300 10,180 C10,60 120,10 240,10 Z M170,130 H310 V230 H170 Z\"/></svg>\n");
    }
    auto pattern_job = [&](const std::string& title, std::vector<std::string> args,
                           const std::string& image, const std::string& note = "") {
        jobs.push_back({13, title, "patterns/" + image, note, std::move(args)});
    };
    pattern_job("Reference: two-colour sketchy hatching (98 strokes)",
                {"draw", pat("hatching.svg"), "-o", pat("hatching.png"), "--size", "280x260"},
                "hatching.png");
    pattern_job("Its analysis at ε = 3: 49 elements, the unskewed Delaunay neighbourhoods",
                {"analyze", pat("hatching.svg"), "-e", "3", "-o", pat("hatching_analysis.svg")},
                "hatching_analysis.svg");
    pattern_job("Synthesised in a 420 × 300 rectangle, 2 rings",
                {"synth", pat("hatching.svg"), "-e", "3", "--rect", "420x300", "-o",
                 pat("hatching_rect.svg"), "--report", pat("hatching_rect.json")},
                "hatching_rect.svg", "The report, hatching_rect.json, compares the statistics.");
    pattern_job("The same with variation 0.8 (parameters exchanged, positions jittered)",
                {"synth", pat("hatching.svg"), "-e", "3", "--rect", "420x300", "--variation", "0.8",
                 "-o", pat("hatching_varied.svg")},
                "hatching_varied.svg");
    pattern_job("Inside a region with a hole (even-odd)",
                {"synth", pat("hatching.svg"), "-e", "3", "--region", pat("region.svg"), "-o",
                 pat("hatching_region.svg"), "--rings", "3"},
                "hatching_region.svg");
    pattern_job("Reference, 1D: hatches turning and growing along a line",
                {"draw", pat("gradient.svg"), "-o", pat("gradient.png")}, "gradient.png");
    pattern_job("Along a curve, 5 rings, turned with the path: the turn and the growth continue",
                {"synth", pat("gradient.svg"), "-e", "3", "--path", pat("path.svg"), "--orient",
                 "--rings", "5", "-o", pat("gradient_path.svg")},
                "gradient_path.svg");
    pattern_job("The same with variation 0.6: lengths and angles exchanged, positions jittered",
                {"synth", pat("gradient.svg"), "-e", "3", "--path", pat("path.svg"), "--orient",
                 "--rings", "5", "--variation", "0.6", "-o", pat("gradient_path_varied.svg")},
                "gradient_path_varied.svg");
    pattern_job("Reference, 1D: alternating brush strokes",
                {"draw", pat("alternating.svg"), "-o", pat("alternating.png")}, "alternating.png");
    pattern_job("Along the curve: the colours keep alternating",
                {"synth", pat("alternating.svg"), "-e", "2", "--path", pat("path.svg"), "--orient",
                 "-o", pat("alternating_path.svg")},
                "alternating_path.svg");
    if (fs::exists(data / "deb/usr/share/hershey-fonts/futural.jhf")) {
        const std::string font = (data / "deb/usr/share/hershey-fonts/futural.jhf").string();
        pattern_job("Reference: small figures, Hershey glyphs (hershey-fonts-data)",
                    {"draw", font, "--text", "o  x  *  o  x\n*  o  x  *  o\nx  *  o  x  *",
                     "--text-size", "24", "-o", pat("glyphs.svg")},
                    "glyphs.svg");
        pattern_job("Synthesised at ε = 6 (each glyph one element), 2 rings",
                    {"synth", pat("glyphs.svg"), "-e", "6", "--rect", "420x220", "-o",
                     pat("glyphs_rect.svg")},
                    "glyphs_rect.svg");
    }

    // Dynamic patterns.
    render_job(14, "halftone", bunny, "bunny_halftone.png", {"--style", "halftone"});
    render_job(14, "hatching (cross-hatching in the darks)", bunny, "bunny_hatching.png",
               {"--style", "hatching"});
    render_job(14, "paper", wuson, "wuson_paper.png", {"--style", "paper", "--view", "1,-0.3,0.2"});
    // A sequence with its measured sliding (--report NAME_sliding.json), summarised in the note.
    auto sliding_job = [&](const std::string& title, const std::string& mesh,
                           const std::string& name, std::vector<std::string> extra,
                           const std::string& note, int frames) {
        const std::string report = out(name.substr(0, name.size() - 4) + "_sliding.json");
        extra.insert(extra.end(), {"--report", report});
        render_job(14, title, mesh, name, extra, note, frames);
        jobs.back().sliding_report = report;
    };
    sliding_job("Halftone on an orbit", bunny, "halftone_orbit.png",
                {"--style", "halftone", "--frames", "4", "--camera-path", "orbit:24"},
                "The report: render/halftone_orbit_sliding.json.", 4);
    sliding_job("Halftone on a zoom ×3: the dots stay the same size", bunny, "halftone_zoom.png",
                {"--style", "halftone", "--frames", "4", "--camera-path", "zoom:3"}, "", 4);
    if (!engine.empty())
        sliding_job("Hatching on the engine's parts turning: one pattern frame each", engine,
                    "engine_hatching.png",
                    {"--style", "hatching", "--view", "-1,-0.6,-0.8", "--crease-angle", "40",
                     "--frames", "3", "--camera-path", "orbit:20"},
                    "", 3);
    render_job(14, "Fig. 4.2(b): highlight hatching, a light ink on a dark ground", bunny,
               "bunny_hatching_highlight.png", {"--style", "hatching-highlight"},
               "The light is put where the picture should be dark (the thesis' trick).");
    sliding_job("Fig. 4.3: hatching on a zoom ×4, the strokes keep their thickness", bunny,
                "hatching_zoom.png",
                {"--style", "hatching", "--frames", "5", "--camera-path", "zoom:4"}, "", 5);
    sliding_job(
        "Two objects moving differently: the torus rolls and slides right, the sphere "
        "rises and grows",
        "builtin:pair", "pair_halftone.png",
        {"--style", "halftone", "--view", "0,0,-1", "--frames", "5", "--object-motion",
         "0:spin:90,z+0:move:0.25,0,0+1:move:-0.15,0.08,0+1:scale:1.4"},
        "One pattern frame per object (--object-motion).", 5);
    sliding_job("Fig. 4.4, the bad case: the torus turns about a vertical axis in the image plane",
                "builtin:pair", "pair_turn_hatching.png",
                {"--style", "hatching", "--view", "0,0,-1", "--frames", "5", "--object-motion",
                 "0:spin:60,y"},
                "A 2D similarity cannot follow this motion: the pattern swims (the sliding "
                "figures say how much); the sphere stays still.",
                5);

    // Painterly rendering: the variants as style files beside the presets.
    {
        const std::size_t P = 15;
        auto paint_style = [&](const std::string& name, nlohmann::json painterly,
                               const std::string& background = "#efe6d2") {
            const fs::path f = dir / "styles" / ("painterly-" + name + ".json");
            write_text(f, nlohmann::json(
                              {{"renderer", "painterly"},
                               {"background", background},
                               {"lights", {{{"direction", {-0.5, 0.6, 0.6}}, {"space", "camera"}}}},
                               {"painterly", painterly}})
                                  .dump(2) +
                              "\n");
            return f.string();
        };
        render_job(P, "Fig. 3.1: the painterly preset", bunny, "bunny_painterly.png",
                   {"--style", "painterly"});
        render_job(P, "Two layers: a broad wash, then pencil along the curvature", wuson,
                   "wuson_painterly_layers.png",
                   {"--style", "painterly-layers", "--view", "1,-0.3,0.2"});
        const std::string phong =
            paint_style("phong", {{"epsilon", 9},
                                  {"k", 2},
                                  {"shading", "phong"},
                                  {"length", 26},
                                  {"orientation", "curvature"},
                                  {"brush", "paint"},
                                  {"jitter", {{"color", 6}, {"size", 0.2}, {"angle", 8}}}});
        render_job(P, "Colour from Phong shading: the highlight stays a highlight", "builtin:torus",
                   "painterly_phong.png", {"--style", phong, "--view", "0,-0.7,-1"});
        render_job(P, "Fig. 3.6: zooming in ×3, new strokes keep the density", bunny,
                   "painterly_zoom.png",
                   {"--style", "painterly", "--frames", "4", "--camera-path", "zoom:3", "--report",
                    out("painterly_zoom_strokes.json")},
                   "", 4);
        jobs.back().stroke_report = out("painterly_zoom_strokes.json");
        const nlohmann::json base = {{"epsilon", 10},
                                     {"k", 2},
                                     {"shading", "warm"},
                                     {"length", 60},
                                     {"angle", 30},
                                     {"brush", "round"},
                                     {"jitter", {{"color", 4}, {"size", 0.2}, {"angle", 6}}}};
        for (auto [name, color, depth] :
             {std::tuple{"none", false, false}, std::tuple{"depth", false, true},
              std::tuple{"color", true, false}, std::tuple{"both", true, true}}) {
            nlohmann::json pj = base;
            pj["color_threshold"] = color ? nlohmann::json(12) : nlohmann::json(false);
            pj["depth_threshold"] = depth ? nlohmann::json(0.04) : nlohmann::json(false);
            const std::string st = paint_style(std::string("cutoff-") + name, pj);
            render_job(P, std::string("Fig. 3.8: cut-off on ") + name, bunny,
                       std::string("painterly_cutoff_") + name + ".png", {"--style", st});
        }
        render_job(P, "Fig. 3.10: the light moves, the strokes follow the lighting", bunny,
                   "painterly_light.png",
                   {"--style", "painterly", "--frames", "3", "--light-orbit", "150"}, "", 3);
        const std::string bent = paint_style("bent", {{"epsilon", 8},
                                                      {"k", 2},
                                                      {"shading", "dusk"},
                                                      {"length", 36},
                                                      {"orientation", "silhouette"},
                                                      {"bending", 60},
                                                      {"brush", "paint"}});
        const std::string dots =
            paint_style("short", {{"epsilon", 10},
                                  {"k", 2},
                                  {"shading", "dusk"},
                                  {"length", 12},
                                  {"thickness_from", "curvature"},
                                  {"brush", "round"},
                                  {"jitter", {{"color", 8}, {"size", 0.3}, {"angle", 20}}}});
        const std::string diagonal = paint_style("diagonal", {{"epsilon", 8},
                                                              {"k", 2.5},
                                                              {"shading", "dusk"},
                                                              {"length", 70},
                                                              {"angle", 40},
                                                              {"brush", "pencil"},
                                                              {"color_threshold", 25}});
        render_job(P, "Fig. 3.11: bent strokes along the silhouettes", wuson, "painterly_bent.png",
                   {"--style", bent, "--view", "1,-0.3,0.2"});
        render_job(P, "Fig. 3.11: short strokes, thinner where the curvature is high", wuson,
                   "painterly_short.png", {"--style", dots, "--view", "1,-0.3,0.2"});
        render_job(P, "Fig. 3.11: long diagonal strokes", wuson, "painterly_diagonal.png",
                   {"--style", diagonal, "--view", "1,-0.3,0.2"});
        for (const char* brush : {"pencil", "paint", "wash"}) {
            const std::string st =
                paint_style(std::string("brush-") + brush, {{"epsilon", 12},
                                                            {"k", 2},
                                                            {"shading", "dusk"},
                                                            {"length", 36},
                                                            {"orientation", "curvature"},
                                                            {"brush", brush}});
            render_job(P, std::string("Fig. 3.12: the ") + brush + " brush", bunny,
                       std::string("painterly_brush_") + brush + ".png", {"--style", st});
        }
        for (auto [name, amount] : {std::pair{"jitter-1", 1.0}, std::pair{"jitter-2", 2.0}}) {
            const std::string st = paint_style(
                name, {{"epsilon", 14},
                       {"k", 2},
                       {"shading", "dusk"},
                       {"length", 30},
                       {"brush", "paint"},
                       {"jitter",
                        {{"color", 7 * amount}, {"size", 0.15 * amount}, {"angle", 10 * amount}}}});
            render_job(P, std::string("Fig. 3.13: jitter ×") + (amount > 1 ? "2" : "1"),
                       "builtin:pair", std::string("painterly_") + name + ".png",
                       {"--style", st, "--view", "0,-0.3,-1"});
        }
        render_job(P, "An orbit: strokes age in and out", bunny, "painterly_orbit.png",
                   {"--style", "painterly", "--frames", "8", "--camera-path", "orbit:40",
                    "--report", out("painterly_orbit_strokes.json")},
                   "", 8);
        jobs.back().stroke_report = out("painterly_orbit_strokes.json");
    }

    render_job(8, "xtoon-motion", bunny, "xtoon_motion.png",
               {"--style", "xtoon-motion", "--frames", "4", "--camera-path", "orbit:40"},
               "Frame 0 has no previous frame: full detail.", 4);
    render_job(8, "xtoon-layers", bunny, "xtoon_layers.png", {"--style", "xtoon-layers"});

    Progress progress("demo", jobs.size());
    const log::Level level = log::level();
    for (const auto& j : jobs) {
        std::vector<std::string> args = j.args;
        args.push_back("--quiet");
        int rc = run(args);
        log::set_level(level);
        if (rc != 0) throw InputError("demo step failed: " + command_line(j.args));
        std::string note = j.note;
        if (!j.sliding_report.empty()) note += sliding_summary(j.sliding_report);
        if (!j.stroke_report.empty()) note += stroke_summary(j.stroke_report);
        if (j.shown) {
            auto& items = sections[j.section].items;
            if (j.frames == 1) {
                items.push_back({j.title, j.image, command_line(j.args), note, {}});
            } else {
                // The sequence played, then its frames one by one.
                std::vector<std::string> frames;
                for (int i = 0; i < j.frames; ++i)
                    frames.push_back(frame_path(j.image, i, j.frames));
                items.push_back({fmt::format("{} (animated, {} frames)", j.title, j.frames),
                                 frames.front(), command_line(j.args), note, frames});
                for (int i = 0; i < j.frames; ++i)
                    items.push_back({fmt::format("{}, frame {} of {}", j.title, i, j.frames),
                                     frames[static_cast<std::size_t>(i)],
                                     command_line(j.args),
                                     "",
                                     {}});
            }
            for (const auto& [title, image] : j.also)
                items.push_back({title, image, command_line(j.args), "", {}});
        }
        progress.advance();
    }
    progress.finish();
    sections.push_back(studio_section(dir, "builtin:torus"));
    sections.push_back(scale_section(dir));
    sections.push_back(python_section(dir));
    sections.push_back(color_section());

    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fs::path index = dir / "index.html";
    write_text(index, page(sections, secs));
    if (common.json) {
        nlohmann::json imgs = nlohmann::json::array();
        for (const auto& s : sections)
            for (const auto& it : s.items) imgs.push_back((dir / it.image).string());
        print_json(
            {{"verb", "demo"}, {"index", index.string()}, {"images", imgs}, {"seconds", secs}});
    } else if (!common.quiet) {
        std::printf("%s\n", fs::absolute(index).string().c_str());
    }
    return 0;
}

}  // namespace

Verb add_demo(CLI::App& app, Common& common) {
    auto o = std::make_shared<DemoOptions>();
    CLI::App* sub =
        app.add_subcommand("demo", "Make the gallery: an HTML page of what depict does");
    sub->add_option("-o,--output", o->output, "Gallery folder")->capture_default_str();
    sub->add_option("--size", o->size, "Size of each rendering")->capture_default_str();
    sub->add_option("--data", o->data,
                    "Test-data cache (default $DEPICT_TEST_DATA or ~/.cache/depict/test-data)");
    add_common(*sub, common);
    return {sub, [o, &common]() { return run_demo(*o, common); }};
}

}  // namespace depict::cli
