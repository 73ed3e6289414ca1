// depict styles [STYLE]: the built-in styles, one style checked, or the style schema (every
// parameter with its type, range, default and doc line) as JSON or as docs/style-reference.md.
#include <fmt/format.h>

#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/render/style_renderer.h"
#include "depict/scene/style.h"
#include "depict/scene/style_schema.h"

namespace depict::cli {
namespace {

struct StylesOptions {
    std::string style, output;
    bool schema = false, markdown = false;
};

int run_styles(const StylesOptions& o, const Common& common) {
    if (o.schema && o.markdown) throw InputError("give --schema or --markdown, not both");
    if (!o.style.empty() && (o.schema || o.markdown))
        throw InputError("--schema and --markdown describe every style: give no STYLE");
    if (!o.output.empty()) {
        check_output(o.output, {o.markdown ? ".md" : ".json"}, "--output");
        if (!o.schema && !o.markdown) throw InputError("--output needs --schema or --markdown");
    }
    std::string text;
    if (o.schema) {
        text = scene::style_schema_json().dump(2) + "\n";
    } else if (o.markdown) {
        text = scene::style_schema_markdown();
    } else if (!o.style.empty()) {
        // One style, read as its renderer reads it: every error it would give now.
        const scene::Style s = scene::load_style(o.style);
        render::check_style(s);
        const std::string name = s.doc.value("name", o.style);
        if (common.json)
            print_json({{"verb", "styles"},
                        {"style", o.style},
                        {"name", name},
                        {"renderer", s.shading},
                        {"valid", true}});
        else
            log::info("{}: a valid {} style", o.style, s.shading);
        return 0;
    } else {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& n : scene::builtin_style_names()) {
            const scene::Style s = scene::load_style(n);
            list.push_back({{"name", n},
                            {"renderer", s.shading},
                            {"description", s.doc.value("description", "")}});
        }
        if (common.json) {
            print_json({{"verb", "styles"}, {"styles", list}});
        } else {
            for (const auto& e : list)
                text += fmt::format("{:<22} {:<10} {}\n", e["name"].get<std::string>(),
                                    e["renderer"].get<std::string>(),
                                    e["description"].get<std::string>());
        }
    }
    if (!o.output.empty()) {
        check_not_input(o.output);
        write_file_atomic(o.output, text);
        log::info("wrote {}", o.output);
    } else {
        std::fputs(text.c_str(), stdout);
    }
    return 0;
}

}  // namespace

Verb add_styles(CLI::App& app, Common& common) {
    auto o = std::make_shared<StylesOptions>();
    CLI::App* sub = app.add_subcommand(
        "styles",
        "List the built-in styles, check one style (a preset or a JSON file), or print the style "
        "schema: every parameter with its type, range, default and meaning");
    sub->add_option("style", o->style, "A style to check: a preset name or a JSON file");
    sub->add_flag("--schema", o->schema, "Print the schema as JSON");
    sub->add_flag("--markdown", o->markdown, "Print the schema as docs/style-reference.md");
    sub->add_option("-o,--output", o->output, "Write the schema here (.json or .md)");
    add_common(*sub, common);
    return {sub, [o, &common]() { return run_styles(*o, common); }};
}

}  // namespace depict::cli
