// depict demo -o DIR: the gallery. Its sections are data (data/gallery/NNN-name.json, read by
// gallery.cpp): each item's command lines run here through the same parser as the shell's, and
// the page (gallery_page.cpp) shows each picture under the command that made it. Docs pictures
// are outputs of named items: --docs writes them, --docs-check compares them.
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <set>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/core/progress.h"
#include "depict/image/io.h"
#include "depict/image/video.h"
#include "depict/scene/style.h"
#include "gallery.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct DemoOptions {
    std::string output = "out/gallery";
    std::string size = "640x480";
    std::string data;     // test-data cache
    std::string gallery;  // the sections' folder
    std::vector<std::string> sections;
    bool list = false;
    std::string docs, docs_check;
};

fs::path default_data_dir(const std::string& given) {
    if (!given.empty()) return given;
    if (const char* e = std::getenv("DEPICT_TEST_DATA")) return e;
    if (const char* h = std::getenv("HOME")) return fs::path(h) / ".cache/depict/test-data";
    return {};
}

// The sections to run: those asked for (all without --section) and the ones they need, in the
// gallery's order.
std::vector<const gallery::Section*> selected(const gallery::Gallery& g,
                                              const std::vector<std::string>& asked) {
    std::set<std::string> want;
    std::vector<std::string> todo = asked;
    if (asked.empty())
        for (const auto& s : g.sections) todo.push_back(s.id);
    while (!todo.empty()) {
        const std::string id = todo.back();
        todo.pop_back();
        const gallery::Section* s = g.find(id);
        if (!s) {
            std::string valid;
            for (const auto& x : g.sections) valid += (valid.empty() ? "" : ", ") + x.id;
            throw InputError("--section: no section '" + id + "' (valid: " + valid + ")");
        }
        if (want.insert(id).second) todo.insert(todo.end(), s->needs.begin(), s->needs.end());
    }
    std::vector<const gallery::Section*> out;
    for (const auto& s : g.sections)
        if (want.count(s.id)) out.push_back(&s);
    return out;
}

// Runs the items and keeps what the page and the docs need.
class Runner {
  public:
    Runner(const DemoOptions& o, fs::path dir, fs::path assets)
        : dir_(std::move(dir)), data_(default_data_dir(o.data)) {
        const char* sk = std::getenv("DEPICT_SKETCHES");
        sketches_ =
            sk && *sk
                ? fs::path(sk)
                : fs::weakly_canonical(fs::path(DEPICT_SOURCE_DIR) / "../shared/data/sketches");
        vars_.set("out", dir_.string());
        vars_.set("size", o.size);
        vars_.set("data", data_.string());
        vars_.set("sketches", sketches_.string());
        vars_.set("source", DEPICT_SOURCE_DIR);
        vars_.set("assets", assets.string());
        shown_ = vars_;
        shown_.set("out", "\x01");  // outputs shown relative to the gallery
    }

    void resolve(const std::vector<gallery::Input>& inputs) {
        for (const auto& in : inputs) {
            std::optional<std::string> value;
            for (const auto& f : in.files) {
                auto p = vars_.expand(f);
                if (p && !p->empty() && fs::is_regular_file(*p)) {
                    value = p;
                    break;
                }
            }
            if (!value && !in.otherwise.empty()) {
                value = vars_.expand(in.otherwise);
                if (!in.warn.empty()) log::warn("{}", in.warn);
            }
            if (value) {
                vars_.set(in.name, *value);
                shown_.set(in.name, *value);
            } else {
                vars_.set_unavailable(in.name);
                shown_.set_unavailable(in.name);
            }
        }
    }

    // The section's folders cleaned and files copied, then each item run into its cards.
    gallery::PageSection run(const gallery::Section& s, Progress& progress) {
        gallery::PageSection ps;
        ps.section = &s;
        ps.intro = shown(s.intro);
        std::error_code ec;
        for (const auto& c : s.clean) fs::remove_all(dir_ / c, ec);
        for (const auto& f : s.files) {
            auto from = vars_.expand(f.from);
            if (!from || !fs::is_regular_file(*from)) continue;  // test data not here
            const fs::path to = dir_ / f.to;
            fs::create_directories(to.parent_path(), ec);
            write_file_atomic(to, read_file(*from));
        }
        int need_display = 0;
        for (const auto& it : s.items) {
            if (!run_item(it, ps, need_display)) log::verbose("demo: left out {}", it.where);
            progress.advance();
        }
        if (need_display > 0)
            ps.remark += fmt::format(
                " <i>Not shown here: {} picture(s) that need a display (this machine has none "
                "and no xvfb-run).</i>",
                need_display);
        return ps;
    }

    const std::map<std::string, fs::path>& docs() const { return docs_; }
    const std::set<std::string>& docs_left_out() const { return docs_left_out_; }

  private:
    // Shown form of a string: outputs relative to the gallery.
    std::string shown(const std::string& s) const {
        std::string v = *shown_.expand(s);
        for (std::size_t p; (p = v.find("\x01/")) != std::string::npos;) v.erase(p, 2);
        for (std::size_t p; (p = v.find('\x01')) != std::string::npos;) v.replace(p, 1, ".");
        return v;
    }

    bool missing_input(const std::string& arg) const {
        for (const fs::path& root : {data_, sketches_})
            if (!root.empty() && arg.rfind(root.string() + "/", 0) == 0 && !fs::exists(arg))
                return true;
        return false;
    }

    // Runs `it`; false when it was left out (an input missing, no display for a window).
    bool run_item(const gallery::Item& it, gallery::PageSection& ps, int& need_display) {
        // Left out: its docs pictures are not checked, and the files of the gallery it names
        // are not made, so a later item that reads one is left out too.
        auto leave_out = [&] {
            for (const auto& [name, out] : it.docs) docs_left_out_.insert(name);
            for (const auto& c : it.commands)
                for (const auto& a : c)
                    if (auto v = vars_.expand(a); v && v->rfind(dir_.string() + "/", 0) == 0)
                        not_made_.insert(*v);
            return false;
        };
        // "write": a JSON file (a scene document naming the inputs) put into the gallery first.
        if (!it.write_to.empty()) {
            bool missing = false;
            std::function<void(nlohmann::json&)> expand = [&](nlohmann::json& v) {
                if (v.is_string()) {
                    auto e = vars_.expand(v.get<std::string>());
                    if (!e || missing_input(*e))
                        missing = true;
                    else
                        v = *e;
                }
                if (v.is_structured())
                    for (auto& e : v) expand(e);
            };
            nlohmann::json doc = it.write_json;
            expand(doc);
            if (missing) return leave_out();
            const fs::path to = dir_ / it.write_to;
            std::error_code ec;
            fs::create_directories(to.parent_path(), ec);
            write_file_atomic(to, doc.dump(2) + "\n");
        }
        std::vector<std::vector<std::string>> commands;
        for (const auto& c : it.commands) {
            std::vector<std::string> args;
            for (const auto& a : c) {
                auto v = vars_.expand(a);
                if (!v || missing_input(*v) || not_made_.count(*v)) return leave_out();
                args.push_back(*v);
            }
            commands.push_back(args);
        }
        // The folders of the outputs (any argument inside the gallery) made first.
        for (const auto& args : commands)
            for (const auto& a : args)
                if (a.rfind(dir_.string() + "/", 0) == 0) {
                    std::error_code ec;
                    fs::create_directories(fs::path(a).parent_path(), ec);
                }
        std::string command;
        for (const auto& c : it.commands) {
            std::vector<std::string> args;
            for (const auto& a : c) args.push_back(shown(a));
            command += (command.empty() ? "" : "\n") + command_line(args);
        }
        if (!it.python.empty()) return run_python(*vars_.expand(it.python), ps);
        for (const auto& args : commands) {
            if (it.window) {
                if (!window_command(args)) {
                    if (window_prefix_ == "none") ++need_display;
                    log::warn("demo: {} could not run", it.where);
                    return leave_out();
                }
                continue;
            }
            std::vector<std::string> quiet = args;
            quiet.push_back("--quiet");
            const log::Level level = log::level();
            const int rc = cli::run(quiet);
            log::set_level(level);
            if (rc != 0) throw InputError(it.where + ": demo step failed: " + command_line(args));
        }
        for (const auto& [name, out] : it.docs) docs_[name] = dir_ / *vars_.expand(out);
        if (!it.shown) return true;
        std::string note = shown(it.note);
        const std::string title = shown(it.title);
        if (!it.sliding.empty()) note += gallery::sliding_summary(*vars_.expand(it.sliding));
        if (!it.strokes.empty()) note += gallery::stroke_summary(*vars_.expand(it.strokes));
        if (!it.identical.empty()) note += identical(it);
        const std::string image = *vars_.expand(it.image);
        if (it.frames == 1) {
            ps.cards.push_back({title, image, command, note, it.figure, {}, ""});
        } else {
            // The sequence played, then its frames one by one.
            std::vector<std::string> frames;
            for (int i = 0; i < it.frames; ++i) frames.push_back(frame_path(image, i, it.frames));
            ps.cards.push_back({fmt::format("{} (animated, {} frames)", title, it.frames),
                                frames.front(), command, note, it.figure, frames,
                                sequence_video(image, frames)});
            for (int i = 0; i < it.frames; ++i)
                ps.cards.push_back({fmt::format("{}, frame {} of {}", title, i, it.frames),
                                    frames[static_cast<std::size_t>(i)],
                                    command,
                                    "",
                                    "",
                                    {},
                                    ""});
        }
        for (const auto& a : it.also)
            ps.cards.push_back({shown(a.title), *vars_.expand(a.image), command, "", "", {}, ""});
        return true;
    }

    // A sequence's frames as a WebM video beside them (STEM.webm, 4 frames a second up to 8
    // frames, else 12), the gallery's path of it; "" without ffmpeg (the frames cycle then).
    std::string sequence_video(const std::string& image, const std::vector<std::string>& frames) {
        if (!image::have_ffmpeg()) return "";
        const fs::path rel = fs::path(image).replace_extension(".webm");
        image::Image first = image::read_image(dir_ / frames.front());
        image::VideoOptions vo;
        vo.fps = frames.size() <= 8 ? 4.0 : 12.0;
        image::VideoWriter video(dir_ / rel, first.width(), first.height(), vo);
        video.add(first);
        for (std::size_t i = 1; i < frames.size(); ++i)
            video.add(image::read_image(dir_ / frames[i]));
        video.finish();
        return rel.string();
    }

    // " N of M frames byte-identical." for the files of two folders of the gallery.
    std::string identical(const gallery::Item& it) const {
        const fs::path a = dir_ / *vars_.expand(it.identical),
                       b = dir_ / *vars_.expand(it.identical_to);
        int same = 0, count = 0;
        for (const auto& e : fs::directory_iterator(a)) {
            if (!e.is_regular_file() || e.path().extension() != ".png") continue;
            ++count;
            const fs::path other = b / e.path().filename();
            same += fs::exists(other) && read_file(e.path()) == read_file(other) ? 1 : 0;
        }
        return fmt::format(" {} of {} frames byte-identical.", same, count);
    }

    // A command that opens a window: this program as a process, under xvfb-run without a display.
    bool window_command(const std::vector<std::string>& args) {
        if (window_prefix_.empty()) {
            if (std::getenv("DISPLAY"))
                window_prefix_ = " ";
            else if (std::system("command -v xvfb-run >/dev/null 2>&1") == 0)
                window_prefix_ = "xvfb-run -a -s '-screen 0 1600x1000x24' ";
            else
                window_prefix_ = "none";
        }
        if (window_prefix_ == "none") return false;
        std::error_code ec;
        const fs::path self = fs::read_symlink("/proc/self/exe", ec);
        if (ec) return false;
        std::string cmd = window_prefix_ + shell_quote(self.string());
        for (const auto& a : args) cmd += " " + shell_quote(a);
        cmd += " --quiet >/dev/null 2>&1";
        return std::system(cmd.c_str()) == 0;
    }

    // A Python script given the gallery folder; it prints a JSON list of {title, image, code}.
    bool run_python(const std::string& script, gallery::PageSection& ps) {
#if defined(DEPICT_PYTHON_EXECUTABLE) && defined(DEPICT_PYTHON_DIR)
        if (!fs::exists(fs::path(DEPICT_PYTHON_DIR) / "depict") || !fs::exists(script)) {
            ps.remark += " <i>Not shown here: the Python package was not built.</i>";
            return false;
        }
        const fs::path listing = dir_ / "python_gallery.json";
        const std::string cmd = "PYTHONPATH=" + shell_quote(DEPICT_PYTHON_DIR) + " " +
                                shell_quote(DEPICT_PYTHON_EXECUTABLE) + " " + shell_quote(script) +
                                " " + shell_quote(dir_.string()) + " > " +
                                shell_quote(listing.string()) + " 2>/dev/null";
        bool ok = true;
        try {
            if (std::system(cmd.c_str()) != 0) throw InputError("the gallery script failed");
            for (const auto& it : nlohmann::json::parse(read_file(listing)))
                ps.cards.push_back({it.at("title").get<std::string>(),
                                    it.at("image").get<std::string>(),
                                    it.at("code").get<std::string>(),
                                    "",
                                    "",
                                    {},
                                    ""});
        } catch (const std::exception& e) {
            log::warn("demo: the Python section could not be made ({})", e.what());
            ps.remark += " <i>Not shown here: " + fs::path(script).filename().string() +
                         " failed on this machine.</i>";
            ok = false;
        }
        std::error_code ec;
        fs::remove(listing, ec);
        return ok;
#else
        (void)script;
        ps.remark += " <i>Not shown here: this depict was built without the Python package.</i>";
        return false;
#endif
    }

    fs::path dir_, data_, sketches_;
    gallery::Variables vars_, shown_;
    std::string window_prefix_;
    std::map<std::string, fs::path> docs_;
    std::set<std::string> docs_left_out_;
    std::set<std::string> not_made_;  //!< files of the gallery that left-out items would make
};

// How far two pictures are apart: the mean absolute channel difference and the share of pixels
// with a channel off by more than 0.1; nothing when their sizes differ.
std::optional<std::pair<double, double>> difference(const image::Image& a, const image::Image& b) {
    if (a.width() != b.width() || a.height() != b.height()) return std::nullopt;
    double sum = 0;
    std::size_t off = 0;
    for (std::size_t i = 0; i < a.pixel_count(); ++i) {
        const glm::vec4 d = glm::abs(a.data()[i] - b.data()[i]);
        sum += static_cast<double>(d.r + d.g + d.b + d.a);
        off += std::max(std::max(d.r, d.g), std::max(d.b, d.a)) > 0.1f ? 1 : 0;
    }
    const double n = static_cast<double>(a.pixel_count());
    return std::pair{sum / (4 * n), static_cast<double>(off) / n};
}

// --docs-check DIR: every picture there is an output of an item, within the tolerance.
// `named`: the pictures some item of the whole gallery names (one of a section not run is not
// checked).
int check_docs(const Runner& r, const fs::path& docs, const std::set<std::string>& named,
               const Common& common) {
    int bad = 0, same = 0, skipped = 0;
    for (const auto& e : fs::directory_iterator(docs)) {
        if (!e.is_regular_file() || e.path().extension() != ".png") continue;
        const std::string name = e.path().filename().string();
        auto it = r.docs().find(name);
        if (it == r.docs().end()) {
            if (r.docs_left_out().count(name)) {
                ++skipped;
                log::warn("docs picture {}: its gallery item was left out (input missing)", name);
                continue;
            }
            if (named.count(name)) {
                ++skipped;  // its section was not asked for (--section)
                continue;
            }
            ++bad;
            fmt::print(
                stderr,
                "depict: docs picture {}: no gallery item names it (\"docs\" in data/gallery)\n",
                name);
            continue;
        }
        const auto d = difference(image::read_image(e.path()), image::read_image(it->second));
        // Tolerance: rendering on another Mesa or driver moves edges by a pixel and colours by
        // a few levels; a changed picture moves far more.
        if (!d || d->first > 0.01 || d->second > 0.01) {
            ++bad;
            fmt::print(stderr, "depict: docs picture {} differs from {}: {}\n", name,
                       it->second.string(),
                       d ? fmt::format("mean |Δ| {:.4f}, {:.2f}% of pixels off by > 0.1", d->first,
                                       100 * d->second)
                         : std::string("another size"));
        } else {
            ++same;
        }
    }
    if (!common.quiet)
        std::printf(
            "docs pictures: %d as their gallery items make them, %d differ, %d not made here\n",
            same, bad, skipped);
    return bad == 0 ? 0 : 1;
}

int run_demo(const DemoOptions& o, const Common& common) {
    auto t0 = std::chrono::steady_clock::now();
    parse_size(o.size);
    const fs::path gdir = !o.gallery.empty() ? fs::path(o.gallery)
                          : std::getenv("DEPICT_GALLERY_DATA")
                              ? fs::path(std::getenv("DEPICT_GALLERY_DATA"))
                              : fs::path(DEPICT_SOURCE_DIR) / "data/gallery";
    const gallery::Gallery g = gallery::load(gdir);
    if (o.list) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& s : g.sections) {
            list.push_back({{"id", s.id}, {"title", s.title}, {"items", s.items.size()}});
            if (!common.json)
                std::printf("%-20s %3zu  %s\n", s.id.c_str(), s.items.size(), s.title.c_str());
        }
        if (common.json) print_json({{"verb", "demo"}, {"sections", list}});
        return 0;
    }
    const auto sections = selected(g, o.sections);
    if (!o.docs_check.empty() && !fs::is_directory(o.docs_check))
        throw InputError(o.docs_check, 0, "--docs-check: not a folder");
    fs::path dir(o.output);
    std::error_code ec;
    fs::create_directories(dir / "styles", ec);
    if (ec || !fs::is_directory(dir / "styles"))
        throw InputError(o.output, 0, "cannot create the gallery folder: " + ec.message());
    dir = fs::absolute(dir);

    // The built-in presets, written out for reading and copying.
    for (const auto& [file, text] : scene::builtin_style_documents())
        write_file_atomic(dir / "styles" / file, text);

    Runner runner(o, dir, fs::absolute(gdir / "assets"));
    runner.resolve(g.inputs);
    std::size_t count = 0;
    for (const auto* s : sections) count += s->items.size();
    Progress progress("demo", count);
    std::vector<gallery::PageSection> pages;
    for (const auto* s : sections) pages.push_back(runner.run(*s, progress));
    progress.finish();

    if (!o.docs.empty()) {
        fs::create_directories(o.docs, ec);
        for (const auto& [name, out] : runner.docs())
            write_file_atomic(fs::path(o.docs) / name, read_file(out));
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::time_t now = std::time(nullptr);
    char when[64];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    const fs::path index = dir / "index.html";
    write_file_atomic(index, gallery::page(pages, DEPICT_SOURCE_DIR,
                                           gallery::machine_description() + ", " + when, secs));
    std::set<std::string> named;
    for (const auto& s : g.sections)
        for (const auto& it : s.items)
            for (const auto& [name, out] : it.docs) named.insert(name);
    const int rc = o.docs_check.empty() ? 0 : check_docs(runner, o.docs_check, named, common);
    if (common.json) {
        nlohmann::json imgs = nlohmann::json::array();
        for (const auto& s : pages)
            for (const auto& c : s.cards) imgs.push_back((dir / c.image).string());
        print_json(
            {{"verb", "demo"}, {"index", index.string()}, {"images", imgs}, {"seconds", secs}});
    } else if (!common.quiet) {
        std::printf("%s\n", index.string().c_str());
    }
    return rc;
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
    sub->add_option("--section", o->sections,
                    "Make only this section (and those it needs); repeatable (see --list)");
    sub->add_flag("--list", o->list, "List the sections and stop");
    sub->add_option("--gallery", o->gallery,
                    "Folder of the sections (default $DEPICT_GALLERY_DATA or data/gallery of the "
                    "source tree)");
    sub->add_option("--docs", o->docs, "Also write the docs pictures the items name into DIR");
    sub->add_option("--docs-check", o->docs_check,
                    "Compare every picture of DIR with the item that names it (exit 1 if one "
                    "differs)");
    add_common(*sub, common);
    return {sub, [o, &common]() { return run_demo(*o, common); }};
}

}  // namespace depict::cli
