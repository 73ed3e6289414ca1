#pragma once
//! \file Scene documents (`scene.json`, docs/scenes.md, docs/scene.schema.json): one or more mesh
//! files placed in one world, a style per object (object names or globs → a style and a layer),
//! the camera, the lights and the frames. `depict render scene.json` and the studio read them.
//!
//! An error names the document and the JSON path (`objects[1].match: 'Whel*' matches no
//! object …`); unknown keys are errors, as in style documents.

#include <cstdint>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <vector>

#include "depict/mesh/io.h"
#include "depict/mesh/mesh.h"
#include "depict/scene/style.h"

namespace depict::scene {

//! \brief A mesh file of the scene and where it is placed in the world.
struct SceneMesh {
    std::string file;  //!< as the document names it, resolved against the document's folder
    std::string name;  //!< its objects are MESH/OBJECT when the scene has several meshes
    glm::mat4 transform{1.0f};  //!< translate · rotate (x, then y, then z) · scale
};

//! \brief A style of the scene: a preset's name, a style file or a document written inline.
struct SceneStyle {
    std::string name;    //!< the key in "styles"
    std::string source;  //!< the preset or file named ("" when written inline)
    Style style;
};

//! \brief An entry of "objects": the objects its globs match (by name, by material name, or
//! both) take its style and layer (a later entry matching the same object wins).
struct SceneObjects {
    std::vector<std::string> patterns;   //!< "match": object names (empty: any)
    std::vector<std::string> materials;  //!< "material": material names (empty: any)
    std::size_t style = 0;               //!< into SceneDocument::styles
    int layer = 0;
};

struct SceneDocument {
    std::string file;  //!< the document's path
    std::vector<SceneMesh> meshes;
    std::vector<SceneStyle> styles;  //!< in the document's order
    //! The style of objects no entry matches: an index into styles.
    std::size_t default_style = 0;
    std::vector<SceneObjects> objects;
    std::optional<glm::vec4> background;  //!< linear RGB, straight alpha
    nlohmann::json background_json;       //!< as written (null when not given)
    std::optional<std::pair<int, int>> size;
    std::optional<std::uint64_t> seed;
    // The camera ("camera"): each, when set, as the same CLI option.
    std::string camera;  //!< a file camera by name or index (--camera)
    std::optional<glm::vec3> view;
    std::optional<float> fov;
    bool orthographic = false;
    std::string path;           //!< --camera-path
    std::string object_motion;  //!< --object-motion
    std::string lights;         //!< "style", "file" or "" (not given)
    std::optional<int> frames;
    std::optional<double> fps;
    std::string animation;
    std::optional<double> animation_start;  //!< --animation-start (seconds)
    std::string frame_range;
    std::optional<int> halo_px;  //!< how far a style's lines and strokes reach past its objects
};

//! \brief The keys a document may have at `where`: "" (the top), "meshes[]", "objects[]" or
//! "camera" (docs/scene.schema.json lists the same). \throw InternalError for another place.
const std::vector<std::string>& scene_document_keys(const std::string& where);

//! \brief Whether `path` names a scene document (a .json file: meshes are never JSON here).
bool is_scene_document(const std::filesystem::path& path);

//! \brief Parse a scene document; the styles are loaded (presets, files relative to the
//! document, inline documents) and checked. With `meshes_given` the caller holds the scene's
//! mesh (Python's render_scene(mesh=), the Blender add-on's render engine) and the document
//! names none. \throw InputError naming the file and JSON path.
SceneDocument parse_scene_document(const std::string& text, const std::string& file,
                                   bool meshes_given = false);
//! \brief Read and parse the file. \throw InputError.
SceneDocument load_scene_document(const std::string& file);

//! \brief The scene's meshes read, placed and joined into one (the first file's nodes,
//! animations, cameras and lights stay; the others' cameras and lights are placed with them),
//! objects named MESH/OBJECT when there are several. \throw InputError naming the document's
//! "meshes[i]" and the file.
mesh::TriangleMesh load_scene_mesh(const SceneDocument& doc, const mesh::MeshLimits& limits);

//! \brief Whether `name` matches the glob `pattern` (`*` any run, `?` one character, `[abc]`,
//! `[a-z]`, `[!…]` sets, `\x` the character x). \throw InputError for a malformed glob.
bool glob_match(const std::string& pattern, const std::string& name);
//! \brief \throw InputError (reason only) when `pattern` is not a well-formed glob.
void check_glob(const std::string& pattern);

//! \brief Which style draws which object: objects sharing a style and a layer are a group.
struct StyleAssignment {
    std::vector<Style> styles;             //!< the styles used, in the document's order
    std::vector<std::string> style_names;  //!< their names (the keys of "styles")
    struct Group {
        std::size_t style = 0;  //!< into styles
        int layer = 0;
    };
    std::vector<Group> groups;                //!< in order of (style, layer)
    std::vector<std::uint32_t> object_group;  //!< per object of the mesh
    //! How far (pixels) the lines and strokes of a group reach past its objects' edge onto the
    //! background (0: from the picture's size).
    int halo_px = 0;
};

//! \brief One style for every object (`depict render MESH --style S`).
StyleAssignment single_style(const Style& style, std::size_t objects);

//! \brief Assign the document's styles to `mesh`'s objects. A glob matching none of them is an
//! error naming the entry and listing the objects. \throw InputError.
StyleAssignment assign_styles(const SceneDocument& doc, const mesh::TriangleMesh& mesh);

}  // namespace depict::scene
