#include "depict/gl/shader_source.h"

#include <regex>
#include <set>
#include <sstream>

#include "depict/core/error.h"

namespace depict::gl {
namespace {

void expand(const std::string& name, const std::map<std::string, std::string>& sources,
            PreprocessedSource& out, std::set<std::string>& done, std::vector<std::string>& stack,
            bool is_main, const std::string& defines) {
    auto it = sources.find(name);
    if (it == sources.end()) {
        std::string from = stack.empty() ? "" : " (included from shaders/" + stack.back() + ")";
        throw GlError("shader file shaders/" + name + " not found" + from);
    }
    for (const auto& s : stack)
        if (s == name) throw GlError("shader include cycle through shaders/" + name);
    if (!done.insert(name).second) return;  // each file once, like #pragma once
    stack.push_back(name);
    const int index = static_cast<int>(out.files.size());
    out.files.push_back(name);
    static const std::regex include_re(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    std::istringstream in(it->second);
    std::string line;
    int line_no = 0;
    bool emitted_line = false;
    while (std::getline(in, line)) {
        ++line_no;
        std::smatch m;
        if (is_main && line_no == 1 && line.rfind("#version", 0) == 0) {
            out.text += line + "\n" + defines;
            continue;
        }
        if (!emitted_line) {
            out.text += "#line " + std::to_string(line_no) + " " + std::to_string(index) + "\n";
            emitted_line = true;
        }
        if (std::regex_match(line, m, include_re)) {
            expand(m[1].str(), sources, out, done, stack, false, "");
            out.text += "#line " + std::to_string(line_no + 1) + " " + std::to_string(index) + "\n";
            continue;
        }
        out.text += line + "\n";
    }
    stack.pop_back();
}

}  // namespace

PreprocessedSource preprocess(const std::string& name,
                              const std::map<std::string, std::string>& sources,
                              const std::string& defines) {
    PreprocessedSource out;
    std::set<std::string> done;
    std::vector<std::string> stack;
    expand(name, sources, out, done, stack, true, defines);
    return out;
}

std::string map_info_log(const std::string& log, const std::vector<std::string>& files) {
    static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\):\s*(.*)$)");
    static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::smatch m;
        auto file_of = [&](const std::string& idx) {
            std::size_t i = std::stoul(idx);
            return i < files.size() ? "shaders/" + files[i] : "shaders/<string " + idx + ">";
        };
        if (std::regex_match(line, m, mesa))
            out += file_of(m[1]) + ":" + m[2].str() + ": " + m[4].str() + "\n";
        else if (std::regex_match(line, m, nvidia))
            out += file_of(m[1]) + ":" + m[2].str() + ": " + m[3].str() + "\n";
        else
            out += line + "\n";
    }
    return out;
}

}  // namespace depict::gl
