// The gallery's page: index.html from the sections `depict demo` ran (gallery.h).
#include <fmt/format.h>
#include <sys/utsname.h>

#include <fstream>
#include <thread>

#include "depict/color/difference.h"
#include "depict/color/spaces.h"
#include "depict/core/file.h"
#include "depict/gl/context.h"
#include "gallery.h"

namespace depict::cli::gallery {
namespace {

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

// A file:// URL of an absolute path (each byte outside the unreserved set percent-encoded).
std::string file_url(const std::string& path) {
    std::string u = "file://";
    for (unsigned char c : path) {
        if (std::isalnum(c) || std::string("/-._~").find(static_cast<char>(c)) != std::string::npos)
            u += static_cast<char>(c);
        else
            u += fmt::format("%{:02X}", c);
    }
    return u;
}

// The colour-difference table: the pairs of `table` (Lab triples and sRGB hex pairs) under
// every metric, and the commands that reproduce a cell.
std::string color_table(const nlohmann::json& table) {
    struct Pair {
        color::dvec3 a, b;
    };
    std::vector<Pair> pairs;
    for (const auto& p : table.value("lab", nlohmann::json::array()))
        pairs.push_back({{p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()},
                         {p.at(3).get<double>(), p.at(4).get<double>(), p.at(5).get<double>()}});
    for (const auto& p : table.value("srgb", nlohmann::json::array()))
        pairs.push_back({color::srgb_to_lab(color::parse_hex(p.at(0).get<std::string>())),
                         color::srgb_to_lab(color::parse_hex(p.at(1).get<std::string>()))});
    std::string t = "<table><tr><th>colour 1 (L a b)</th><th></th><th>colour 2</th><th></th>";
    const color::Metric metrics[] = {color::Metric::Cie76, color::Metric::Cie94,
                                     color::Metric::Ciede2000, color::Metric::Din99,
                                     color::Metric::Din99o};
    for (auto m : metrics) t += "<th>ΔE " + color::metric_name(m) + "</th>";
    t += "</tr>\n";
    auto lab = [](const color::dvec3& c) {
        return fmt::format("{:.4f} {:.4f} {:.4f}", c.x, c.y, c.z);
    };
    for (const auto& p : pairs) {
        t += "<tr><td>" + lab(p.a) + "</td><td><span class=\"sw\" style=\"background:" +
             color::to_hex(color::lab_to_srgb(p.a)) + "\"></span></td><td>" + lab(p.b) +
             "</td><td><span class=\"sw\" style=\"background:" +
             color::to_hex(color::lab_to_srgb(p.b)) + "\"></span></td>";
        for (auto m : metrics) t += fmt::format("<td>{:.4f}</td>", color::delta_e(m, p.a, p.b));
        t += "</tr>\n";
    }
    t += "</table>\n";
    std::string commands;
    for (const auto& c : table.value("commands", nlohmann::json::array()))
        commands += (commands.empty() ? "" : "\n") + c.get<std::string>();
    if (!commands.empty())
        t += "<div class=\"cmd\"><button class=\"copy\">copy</button><code>" +
             html_escape(commands) + "</code></div>\n";
    return t;
}

nlohmann::json read_report(const std::string& report) {
    try {
        return nlohmann::json::parse(read_file(report));
    } catch (const std::exception&) {
        return nullptr;
    }
}

const char* kStyle = R"(
body{font:15px/1.45 system-ui,sans-serif;margin:0;background:#f4f3ef;color:#222}
header{background:#1f2433;color:#eee;padding:18px 32px}header h1{margin:0;font-size:24px}
header p{margin:4px 0 0;color:#bbb;font-size:13px}
main{padding:8px 32px 40px}section{margin-top:28px}h2{border-bottom:2px solid #ccc;padding-bottom:4px}
.refs{font-size:13px;color:#555;margin:-6px 0 8px}.refs a{color:#2a5db0}
.grid{display:flex;flex-wrap:wrap;gap:18px}.card{background:#fff;border-radius:8px;padding:10px;
box-shadow:0 1px 3px rgba(0,0,0,.15);width:340px}.card img,.card video{width:100%;border-radius:4px;
background:repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px}
.card h3{font-size:15px;margin:8px 0 4px}.fig{font-size:12px;color:#666}
.cmd{position:relative}.cmd code{display:block;font-size:12px;background:#f0f0f0;
padding:6px 44px 6px 6px;border-radius:4px;white-space:pre-wrap;word-break:break-all}
.copy{position:absolute;right:4px;top:4px;font-size:11px;padding:1px 5px;cursor:pointer}
table{border-collapse:collapse;background:#fff}td,th{border:1px solid #ddd;padding:4px 8px;
font-size:13px;text-align:right}.sw{width:36px;height:22px;display:inline-block;border:1px solid #999;vertical-align:middle}
nav{margin-top:8px;display:flex;flex-wrap:wrap;gap:4px 14px}nav a{color:#9cf;font-size:13px}
)";

// Copy buttons (the clipboard API, or a selection where it is refused) and animations (each
// cycles through its frames; without scripts the first frame stays).
const char* kScript = R"(<script>
document.querySelectorAll('button.copy').forEach(function(b){b.addEventListener('click',function(){
var t=b.parentNode.querySelector('code').textContent;function done(){b.textContent='copied';
setTimeout(function(){b.textContent='copy';},1200);}
if(navigator.clipboard&&window.isSecureContext){navigator.clipboard.writeText(t).then(done,
function(){});}else{var r=document.createRange();r.selectNodeContents(b.parentNode.querySelector('code'));
var s=window.getSelection();s.removeAllRanges();s.addRange(r);try{document.execCommand('copy');done();}catch(e){}}});});
document.querySelectorAll('img.anim').forEach(function(im){
var f=im.dataset.frames.split('|'),i=0;f.forEach(function(s){new Image().src=s;});
setInterval(function(){i=(i+1)%f.length;im.src=f[i];},400);});
</script>
)";

}  // namespace

std::string page(const std::vector<PageSection>& sections, const std::string& source_dir,
                 const std::string& made_on, double seconds) {
    std::size_t pictures = 0;
    for (const auto& s : sections) pictures += s.cards.size();
    std::string h = std::string(
                        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                        "<title>depict gallery</title>\n<style>") +
                    kStyle + "</style></head><body>\n<header><h1>depict gallery</h1>";
    h += fmt::format(
        "<p>{} pictures, each under the command that made it (run in this folder). Made by "
        "depict {} on {} in {:.1f} s.</p><nav>",
        pictures, DEPICT_VERSION, html_escape(made_on), seconds);
    for (const auto& s : sections)
        h += "<a href=\"#" + s.section->id + "\">" + html_escape(s.section->title) + "</a>";
    h += "</nav></header><main>\n";
    for (const auto& ps : sections) {
        const Section& s = *ps.section;
        h += "<section id=\"" + s.id + "\"><h2>" + html_escape(s.title) + "</h2>";
        std::string refs;
        if (!s.docs.empty())
            refs += "Docs: <a href=\"" + file_url(source_dir + "/" + s.docs) + "\">" +
                    html_escape(s.docs) + "</a>";
        if (!s.chapter.empty())
            refs += std::string(refs.empty() ? "" : " · ") + "Thesis ch. " + html_escape(s.chapter);
        if (!refs.empty()) h += "<p class=\"refs\">" + refs + "</p>";
        h += "<p>" + ps.intro + ps.remark + "</p>\n";
        if (!ps.cards.empty()) {
            h += "<div class=\"grid\">\n";
            for (const auto& c : ps.cards) {
                std::string frames;
                for (const auto& f : c.frames) frames += (frames.empty() ? "" : "|") + f;
                if (!c.video.empty())  // the sequence as a video, its first frame the poster
                    h += "<div class=\"card\"><a href=\"" + html_escape(c.video) +
                         "\"><video src=\"" + html_escape(c.video) + "\" poster=\"" +
                         html_escape(c.image) +
                         "\" autoplay loop muted playsinline></video></a><h3>" +
                         html_escape(c.title) + "</h3>";
                else
                    h += "<div class=\"card\"><a href=\"" + html_escape(c.image) +
                         "\"><img src=\"" + html_escape(c.image) + "\" alt=\"" +
                         html_escape(c.title) + "\"" +
                         (frames.empty()
                              ? ""
                              : " class=\"anim\" data-frames=\"" + html_escape(frames) + "\"") +
                         "></a><h3>" + html_escape(c.title) + "</h3>";
                if (!c.figure.empty())
                    h += "<div class=\"fig\">Thesis " + html_escape(c.figure) + "</div>";
                if (!c.note.empty()) h += "<p>" + html_escape(c.note) + "</p>";
                h += "<div class=\"cmd\"><button class=\"copy\">copy</button><code>" +
                     html_escape(c.command) + "</code></div></div>\n";
            }
            h += "</div>\n";
        }
        if (!s.table.is_null()) h += color_table(s.table);
        h += "</section>\n";
    }
    h += kScript;
    h += "</main></body></html>\n";
    return h;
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

std::string machine_description() {
    std::string out;
    struct utsname u {};
    if (uname(&u) == 0) out = fmt::format("{} {} {}", u.sysname, u.release, u.machine);
    std::ifstream cpu("/proc/cpuinfo");
    for (std::string line; std::getline(cpu, line);)
        if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
            out += ", " + line.substr(line.find(':') + 2);
            break;
        }
    out += fmt::format(", {} cores", std::max(1u, std::thread::hardware_concurrency()));
    try {
        out += ", OpenGL: " + gl::headless_context().renderer();
    } catch (const std::exception&) {
        out += ", no OpenGL";
    }
    return out;
}

}  // namespace depict::cli::gallery
