#include "gallery.h"

#include <algorithm>
#include <functional>
#include <regex>
#include <set>

#include "depict/core/error.h"
#include "depict/core/file.h"

namespace depict::cli::gallery {
namespace fs = std::filesystem;
namespace {

// The line of byte `offset` in `text` (1-based), for parse errors.
int line_of(const std::string& text, std::size_t offset) {
    return 1 +
           static_cast<int>(std::count(
               text.begin(),
               text.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text.size())), '\n'));
}

nlohmann::json parse(const fs::path& file) {
    const std::string text = read_file(file);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(file.string(), line_of(text, e.byte), e.what());
    }
}

// The {names} of a string ("{{" and "}}" are braces).
std::vector<std::string> variables_in(std::string s) {
    for (std::size_t p; (p = s.find("{{")) != std::string::npos;) s.erase(p, 2);
    static const std::regex var(R"(\{([^{}]*)\})");
    std::vector<std::string> out;
    for (std::sregex_iterator it(s.begin(), s.end(), var), end; it != end; ++it)
        out.push_back((*it)[1].str());
    return out;
}

// Reads one JSON document, each error naming the file and the JSON path.
class Reader {
  public:
    Reader(fs::path file, std::set<std::string> names)
        : file_(std::move(file)), names_(std::move(names)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& why) const {
        throw InputError(file_.string(), 0, path + ": " + why);
    }
    const nlohmann::json& object(const nlohmann::json& j, const std::string& path,
                                 std::initializer_list<const char*> keys) const {
        if (!j.is_object()) fail(path, "expected an object");
        for (const auto& [k, v] : j.items()) {
            (void)v;
            if (std::none_of(keys.begin(), keys.end(), [&](const char* x) { return k == x; })) {
                std::string valid;
                for (const char* x : keys) valid += (valid.empty() ? "" : ", ") + std::string(x);
                fail(path + "." + k, "unknown key (valid: " + valid + ")");
            }
        }
        return j;
    }
    std::string string(const nlohmann::json& j, const std::string& path, const char* key,
                       bool required = false) const {
        if (!j.contains(key)) {
            if (required) fail(path + "." + key, "missing");
            return "";
        }
        return checked(j.at(key), path + "." + key);
    }
    std::string checked(const nlohmann::json& v, const std::string& path) const {
        if (!v.is_string()) fail(path, "expected a string");
        const std::string s = v.get<std::string>();
        for (const auto& name : variables_in(s))
            if (!names_.count(name)) fail(path, "unknown variable {" + name + "}");
        return s;
    }
    std::vector<std::string> strings(const nlohmann::json& j, const std::string& path) const {
        if (!j.is_array()) fail(path, "expected a list of strings");
        std::vector<std::string> out;
        for (std::size_t i = 0; i < j.size(); ++i)
            out.push_back(checked(j[i], path + "[" + std::to_string(i) + "]"));
        return out;
    }
    const fs::path& file() const { return file_; }

  private:
    fs::path file_;
    std::set<std::string> names_;
};

Item read_item(const Reader& r, const nlohmann::json& j, const std::string& path) {
    r.object(j, path,
             {"title", "note", "figure", "run", "window", "python", "image", "frames", "shown",
              "also", "summary", "identical", "docs", "write"});
    Item it;
    it.where = r.file().filename().string() + ": " + path;
    it.title = r.string(j, path, "title");
    it.note = r.string(j, path, "note");
    it.figure = r.string(j, path, "figure");
    it.image = r.string(j, path, "image");
    it.python = r.string(j, path, "python");
    if (j.contains("run")) {
        const auto& run = j.at("run");
        if (!run.is_array() || run.empty()) r.fail(path + ".run", "expected a command line");
        if (run[0].is_array()) {
            for (std::size_t i = 0; i < run.size(); ++i)
                it.commands.push_back(r.strings(run[i], path + ".run[" + std::to_string(i) + "]"));
        } else {
            it.commands.push_back(r.strings(run, path + ".run"));
        }
        for (std::size_t i = 0; i < it.commands.size(); ++i)
            if (it.commands[i].empty())
                r.fail(path + ".run[" + std::to_string(i) + "]", "an empty command line");
    }
    if (it.commands.empty() == it.python.empty())
        r.fail(path, "an item has either \"run\" or \"python\"");
    if (j.contains("window")) {
        if (!j["window"].is_boolean()) r.fail(path + ".window", "expected true or false");
        it.window = j["window"].get<bool>();
    }
    if (j.contains("shown")) {
        if (!j["shown"].is_boolean()) r.fail(path + ".shown", "expected true or false");
        it.shown = j["shown"].get<bool>();
    }
    if (j.contains("frames")) {
        if (!j["frames"].is_number_integer() || j["frames"].get<int>() < 1 ||
            j["frames"].get<int>() > 1000)
            r.fail(path + ".frames", "expected a whole number of frames, 1 to 1000");
        it.frames = j["frames"].get<int>();
    }
    if (it.shown && it.python.empty() && it.image.empty())
        r.fail(path + ".image", "a shown item names its picture");
    if (j.contains("also")) {
        if (!j["also"].is_array()) r.fail(path + ".also", "expected a list");
        for (std::size_t i = 0; i < j["also"].size(); ++i) {
            const std::string p = path + ".also[" + std::to_string(i) + "]";
            r.object(j["also"][i], p, {"title", "image"});
            it.also.push_back(
                {r.string(j["also"][i], p, "title"), r.string(j["also"][i], p, "image", true)});
        }
    }
    if (j.contains("summary")) {
        const auto& s = r.object(j["summary"], path + ".summary", {"sliding", "strokes"});
        it.sliding = r.string(s, path + ".summary", "sliding");
        it.strokes = r.string(s, path + ".summary", "strokes");
    }
    if (j.contains("identical")) {
        const auto& s = r.object(j["identical"], path + ".identical", {"files", "to"});
        it.identical = r.string(s, path + ".identical", "files", true);
        it.identical_to = r.string(s, path + ".identical", "to", true);
    }
    if (j.contains("write")) {
        const auto& w = r.object(j["write"], path + ".write", {"to", "json"});
        it.write_to = r.string(w, path + ".write", "to", true);
        if (!w.contains("json") || !w["json"].is_object())
            r.fail(path + ".write.json", "expected the JSON object to write");
        it.write_json = w["json"];
        // Every string's variables known (they are expanded when the item runs).
        std::function<void(const nlohmann::json&, const std::string&)> check =
            [&](const nlohmann::json& v, const std::string& at) {
                if (v.is_string()) r.checked(v, at);
                if (v.is_object())
                    for (const auto& [k, e] : v.items()) check(e, at + "." + k);
                if (v.is_array())
                    for (std::size_t i = 0; i < v.size(); ++i)
                        check(v[i], at + "[" + std::to_string(i) + "]");
            };
        check(it.write_json, path + ".write.json");
    }
    if (j.contains("docs")) {
        if (!j["docs"].is_object()) r.fail(path + ".docs", "expected {\"NAME.png\": OUTPUT}");
        for (const auto& [name, v] : j["docs"].items()) {
            if (name.empty() || name.find('/') != std::string::npos ||
                fs::path(name).extension() != ".png")
                r.fail(path + ".docs." + name, "a docs picture is a NAME.png under docs/images");
            it.docs[name] = r.checked(v, path + ".docs." + name);
        }
    }
    return it;
}

Section read_section(const fs::path& file, const std::set<std::string>& names) {
    const Reader r(file, names);
    const nlohmann::json j = parse(file);
    r.object(
        j, "$",
        {"id", "title", "intro", "docs", "chapter", "needs", "clean", "files", "items", "table"});
    Section s;
    s.file = file.string();
    s.id = r.string(j, "$", "id", true);
    if (s.id.empty() ||
        s.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos)
        r.fail("$.id", "an id is lower-case letters, digits and '-'");
    s.title = r.string(j, "$", "title", true);
    s.intro = r.string(j, "$", "intro");
    s.docs = r.string(j, "$", "docs");
    s.chapter = r.string(j, "$", "chapter");
    if (j.contains("needs")) s.needs = r.strings(j["needs"], "$.needs");
    if (j.contains("clean")) s.clean = r.strings(j["clean"], "$.clean");
    for (const auto& c : s.clean)
        if (c.empty() || fs::path(c).is_absolute() || c.find("..") != std::string::npos)
            r.fail("$.clean", "a folder inside the gallery: " + c);
    if (j.contains("files")) {
        if (!j["files"].is_array()) r.fail("$.files", "expected a list");
        for (std::size_t i = 0; i < j["files"].size(); ++i) {
            const std::string p = "$.files[" + std::to_string(i) + "]";
            r.object(j["files"][i], p, {"from", "to"});
            s.files.push_back(
                {r.string(j["files"][i], p, "from", true), r.string(j["files"][i], p, "to", true)});
        }
    }
    if (j.contains("items")) {
        if (!j["items"].is_array()) r.fail("$.items", "expected a list");
        for (std::size_t i = 0; i < j["items"].size(); ++i)
            s.items.push_back(read_item(r, j["items"][i], "$.items[" + std::to_string(i) + "]"));
    }
    if (j.contains("table")) {
        if (!j["table"].is_object() || j["table"].value("kind", "") != "color-differences")
            r.fail("$.table", "the one table kind is {\"kind\": \"color-differences\", ...}");
        s.table = j["table"];
    }
    return s;
}

}  // namespace

const std::vector<std::string>& builtin_variables() {
    // out: the gallery folder; size: --size; data: the test-data cache; sketches: the shared
    // sketches; source: the source tree; assets: data/gallery/assets.
    static const std::vector<std::string> v = {"out",      "size",   "data",
                                               "sketches", "source", "assets"};
    return v;
}

const Section* Gallery::find(const std::string& id) const {
    for (const auto& s : sections)
        if (s.id == id) return &s;
    return nullptr;
}

Gallery load(const fs::path& dir) {
    if (!fs::is_directory(dir))
        throw InputError(dir.string(), 0, "no gallery here (a folder of NNN-name.json sections)");
    Gallery g;
    std::set<std::string> names(builtin_variables().begin(), builtin_variables().end());
    const fs::path inputs = dir / "inputs.json";
    if (fs::exists(inputs)) {
        const nlohmann::json j = parse(inputs);
        Reader r(inputs, names);
        if (!j.is_object()) r.fail("$", "expected {NAME: {\"files\": [...], ...}}");
        std::set<std::string> all = names;  // an input may name another (not itself)
        for (const auto& [name, v] : j.items()) {
            (void)v;
            if (names.count(name)) r.fail("$." + name, "a variable of that name exists already");
            all.insert(name);
        }
        for (const auto& [name, v] : j.items()) {
            const std::string p = "$." + name;
            std::set<std::string> others = all;
            others.erase(name);
            const Reader ri(inputs, others);
            ri.object(v, p, {"files", "otherwise", "warn"});
            Input in;
            in.name = name;
            if (v.contains("files")) in.files = ri.strings(v["files"], p + ".files");
            in.otherwise = ri.string(v, p, "otherwise");
            in.warn = ri.string(v, p, "warn");
            g.inputs.push_back(in);
        }
        names = all;
        // In an order where each input comes after those it names.
        std::vector<Input> ordered;
        std::set<std::string> done(builtin_variables().begin(), builtin_variables().end());
        while (!g.inputs.empty()) {
            auto ready = std::find_if(g.inputs.begin(), g.inputs.end(), [&](const Input& in) {
                std::vector<std::string> texts = in.files;
                texts.push_back(in.otherwise);
                return std::all_of(texts.begin(), texts.end(), [&](const std::string& t) {
                    const auto used = variables_in(t);
                    return std::all_of(used.begin(), used.end(),
                                       [&](const std::string& u) { return done.count(u) > 0; });
                });
            });
            if (ready == g.inputs.end())
                r.fail("$." + g.inputs.front().name, "inputs that name each other in a circle");
            done.insert(ready->name);
            ordered.push_back(*ready);
            g.inputs.erase(ready);
        }
        g.inputs = ordered;
    }
    std::vector<fs::path> files;
    static const std::regex section_name(R"([0-9]{3}-[a-z0-9-]+\.json)");
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && std::regex_match(e.path().filename().string(), section_name))
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(dir.string(), 0, "no NNN-name.json section here");
    for (const auto& f : files) {
        Section s = read_section(f, names);
        if (g.find(s.id)) throw InputError(f.string(), 0, "$.id: a second section " + s.id);
        g.sections.push_back(std::move(s));
    }
    for (const auto& s : g.sections)
        for (const auto& n : s.needs)
            if (!g.find(n)) throw InputError(s.file, 0, "$.needs: no section " + n);
    return g;
}

bool Variables::available(const std::string& name) const {
    auto it = values_.find(name);
    return it != values_.end() && it->second.has_value();
}

std::optional<std::string> Variables::expand(const std::string& text) const {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 2, "{{") == 0 || text.compare(i, 2, "}}") == 0) {
            out += text[i];
            ++i;
            continue;
        }
        if (text[i] != '{') {
            out += text[i];
            continue;
        }
        const std::size_t end = text.find('}', i);
        if (end == std::string::npos) {
            out += text.substr(i);
            break;
        }
        const std::string name = text.substr(i + 1, end - i - 1);
        auto it = values_.find(name);
        if (it == values_.end()) throw InputError("gallery: unknown variable {" + name + "}");
        if (!it->second) return std::nullopt;
        out += *it->second;
        i = end;
    }
    return out;
}

}  // namespace depict::cli::gallery
