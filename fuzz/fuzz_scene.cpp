// Scene documents (scene/scene_document.h) on arbitrary text: the document parsed, its styles
// assigned to a two-object mesh, and the text split at its first newline as a glob and a name.
#include <cstddef>
#include <cstdint>
#include <string>

#include "depict/core/error.h"
#include "depict/mesh/procedural.h"
#include "depict/scene/scene_document.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto doc = depict::scene::parse_scene_document(text, "/nonexistent/scene.json");
        static const depict::mesh::TriangleMesh pair = depict::mesh::make_pair();
        depict::scene::assign_styles(doc, pair);
    } catch (const depict::Error&) {
    }
    const std::size_t cut = text.find('\n');
    try {
        depict::scene::glob_match(text.substr(0, cut),
                                  cut == std::string::npos ? std::string() : text.substr(cut + 1));
    } catch (const depict::Error&) {
    }
    return 0;
}
