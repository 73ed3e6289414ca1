#include "depict/mesh/io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>
#include <unistd.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/isolate.h"
#include "depict/core/log.h"
#include "depict/image/io.h"
#include "depict/mesh/procedural.h"

namespace depict::mesh {
namespace fs = std::filesystem;

namespace {

// Line number of byte offset `pos` in `text`, for error messages.
int line_of(const std::string& text, std::size_t pos) {
    pos = std::min(pos, text.size());
    return 1 +
           static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

// ".GLB" → ".glb": formats are told by their extension, whatever its case.
std::string lower_extension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// The size limit, checked before a mesh is copied anywhere.
void check_triangles(std::size_t n, std::size_t limit, const std::string& name) {
    if (n > limit)
        throw InputError(name, 0,
                         "too large: " + std::to_string(n) + " triangles, more than the " +
                             std::to_string(limit) + " allowed (--max-triangles)");
}

TriangleMesh finish(TriangleMesh m, const std::string& name) {
    validate(m, name);
    std::size_t dropped = weld(m);
    if (dropped > 0) log::verbose("{}: dropped {} degenerate triangles", name, dropped);
    validate(m, name);
    compute_vertex_normals(m);
    return m;
}

// The world transform of the node named `name` (identity without one): cameras and lights are
// placed by the node of their name.
aiMatrix4x4 node_world(const aiScene* scene, const aiString& name) {
    aiMatrix4x4 g;
    if (const aiNode* n = scene->mRootNode->FindNode(name)) {
        g = n->mTransformation;
        for (const aiNode* p = n->mParent; p; p = p->mParent) g = p->mTransformation * g;
    }
    return g;
}

// The file's cameras in world space. aiCamera's pose is relative to the node of the same name;
// its conventions differ by importer (checked on assimp-testmodels' glTF2/cameras/Cameras.gltf
// and Collada/cameras.dae): mHorizontalFOV is the whole horizontal angle (not the half the
// header says), glTF's importer derives it from yfov (assimp 5.2: yfov × aspect; later:
// 2 atan(tan(yfov / 2) aspect)) and also copies the node's translation into mPosition, where
// glTF places a camera at its node's origin looking down −z. Orthographic: mOrthographicWidth
// (half the width) or, from glTF, a zero field of view.
std::vector<FileCamera> file_cameras(const aiScene* scene, const fs::path& path) {
    const std::string ext = lower_extension(path);
    const bool gltf = ext == ".gltf" || ext == ".glb";
    const unsigned major = aiGetVersionMajor(), minor = aiGetVersionMinor();
    const bool linear_gltf_fov = major < 5 || (major == 5 && minor < 3);
    std::vector<FileCamera> out;
    for (unsigned i = 0; i < scene->mNumCameras; ++i) {
        const aiCamera* c = scene->mCameras[i];
        if (!c) continue;
        const aiMatrix4x4 g = node_world(scene, c->mName);
        const aiMatrix3x3 r(g);
        FileCamera fc;
        fc.name = c->mName.length > 0 ? c->mName.C_Str() : "camera" + std::to_string(i);
        const aiVector3D eye = g * (gltf ? aiVector3D(0, 0, 0) : c->mPosition);
        aiVector3D dir = r * (gltf ? aiVector3D(0, 0, -1) : c->mLookAt);
        aiVector3D up = r * (gltf ? aiVector3D(0, 1, 0) : c->mUp);
        if (dir.Length() < 1e-12f || up.Length() < 1e-12f) continue;  // no usable pose
        dir.Normalize();
        up.Normalize();
        fc.eye = glm::vec3(eye.x, eye.y, eye.z);
        fc.direction = glm::vec3(dir.x, dir.y, dir.z);
        fc.up = glm::vec3(up.x, up.y, up.z);
        fc.aspect = c->mAspect > 0.0f && std::isfinite(c->mAspect) ? c->mAspect : 0.0f;
        fc.near_plane = c->mClipPlaneNear > 0.0f ? c->mClipPlaneNear : 0.0f;
        fc.far_plane = c->mClipPlaneFar > fc.near_plane ? c->mClipPlaneFar : 0.0f;
        const float aspect = fc.aspect > 0.0f ? fc.aspect : 1.0f;
        fc.orthographic = c->mOrthographicWidth > 0.0f || !(c->mHorizontalFOV > 0.0f);
        if (fc.orthographic) {
            fc.half_height = c->mOrthographicWidth / aspect;
        } else {
            const double h = c->mHorizontalFOV;
            const double fy =
                gltf && linear_gltf_fov ? h / aspect : 2.0 * std::atan(std::tan(0.5 * h) / aspect);
            fc.fov_y_deg = static_cast<float>(fy * 180.0 / 3.14159265358979323846);
        }
        if (!std::isfinite(fc.eye.x + fc.eye.y + fc.eye.z + fc.fov_y_deg + fc.half_height))
            continue;
        out.push_back(fc);
    }
    return out;
}

// glTF 2's KHR_texture_transform on each material's base-colour texture, read from the
// document itself (assimp 5.2 folds it into a transform of its own conventions and orders the
// materials its own way): by material name (names used once), uv' = T(offset) R(rotation)
// S(scale) uv in glTF's texture space (v down). A .gltf's JSON or a .glb's first chunk;
// anything unreadable gives no transforms.
struct UvTransform {
    glm::vec2 offset{0.0f}, scale{1.0f};
    float rotation = 0.0f;
    glm::vec2 operator()(glm::vec2 uv) const {  // in glTF's convention, v down
        const glm::vec2 s = uv * scale;
        const float c = std::cos(rotation), n = std::sin(rotation);
        return glm::vec2(c * s.x + n * s.y, -n * s.x + c * s.y) + offset;
    }
};

std::map<std::string, UvTransform> gltf_texture_transforms(const fs::path& path) {
    std::map<std::string, UvTransform> out;
    const std::string ext = lower_extension(path);
    if (ext != ".gltf" && ext != ".glb") return out;
    try {
        std::string text = read_file(path.string());
        if (ext == ".glb") {
            if (text.size() < 20) return out;
            std::uint32_t length = 0;
            std::memcpy(&length, text.data() + 12, 4);
            if (length > text.size() - 20) return out;
            text = text.substr(20, length);
        }
        const auto doc = nlohmann::json::parse(text);
        if (!doc.contains("materials") || !doc["materials"].is_array()) return out;
        std::map<std::string, int> uses;
        for (const auto& m : doc["materials"]) ++uses[m.value("name", "")];
        for (const auto& m : doc["materials"]) {
            const std::string name = m.value("name", "");
            if (name.empty() || uses[name] != 1) continue;
            const auto* ext_t = m.contains("pbrMetallicRoughness") &&
                                        m["pbrMetallicRoughness"].contains("baseColorTexture")
                                    ? &m["pbrMetallicRoughness"]["baseColorTexture"]
                                    : nullptr;
            if (ext_t && ext_t->contains("extensions") &&
                (*ext_t)["extensions"].contains("KHR_texture_transform")) {
                const auto& k = (*ext_t)["extensions"]["KHR_texture_transform"];
                UvTransform u;
                if (k.contains("offset"))
                    u.offset = {k["offset"][0].get<float>(), k["offset"][1].get<float>()};
                if (k.contains("scale"))
                    u.scale = {k["scale"][0].get<float>(), k["scale"][1].get<float>()};
                u.rotation = k.value("rotation", 0.0f);
                if (std::isfinite(u.offset.x + u.offset.y + u.scale.x + u.scale.y + u.rotation))
                    out[name] = u;
            }
        }
    } catch (const std::exception&) {  // assimp read it; the extension is then not applied
        out.clear();
    }
    return out;
}

glm::vec3 vec(const aiVector3D& v) { return {v.x, v.y, v.z}; }
glm::quat quat(const aiQuaternion& q) { return glm::normalize(glm::quat(q.w, q.x, q.y, q.z)); }

// The file's nodes (parents first, in the order the objects are visited), the node of each
// object, and its animations' keys in seconds (ticks / ticks per second; a file that states no
// rate keeps its ticks as frames). `index` maps each aiNode to its place.
NodeGraph node_graph(const aiScene* scene, std::map<const aiNode*, int>& index) {
    NodeGraph g;
    std::function<void(const aiNode*, int)> walk = [&](const aiNode* n, int parent) {
        Node node;
        node.name = n->mName.C_Str();
        node.parent = parent;
        const aiMatrix4x4& t = n->mTransformation;
        node.local = glm::transpose(glm::make_mat4(&t.a1));  // assimp's rows are glm's columns
        aiVector3D s, p;
        aiQuaternion r;
        t.Decompose(s, r, p);
        node.translation = vec(p), node.scale = vec(s), node.rotation = quat(r);
        const int here = static_cast<int>(g.nodes.size());
        index[n] = here;
        g.nodes.push_back(std::move(node));
        for (unsigned c = 0; c < n->mNumChildren; ++c) walk(n->mChildren[c], here);
    };
    walk(scene->mRootNode, -1);
    std::map<std::string, int> by_name;
    for (std::size_t i = g.nodes.size(); i-- > 0;) by_name[g.nodes[i].name] = static_cast<int>(i);
    for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
        const aiAnimation* an = scene->mAnimations[a];
        if (!an) continue;
        NodeAnimation anim;
        anim.name = an->mName.length > 0 ? an->mName.C_Str() : "animation" + std::to_string(a);
        anim.in_frames = !(an->mTicksPerSecond > 0.0);
        const double tick = anim.in_frames ? 1.0 : 1.0 / an->mTicksPerSecond;
        for (unsigned c = 0; c < an->mNumChannels; ++c) {
            const aiNodeAnim* ch = an->mChannels[c];
            const auto found = ch ? by_name.find(ch->mNodeName.C_Str()) : by_name.end();
            if (found == by_name.end()) continue;
            NodeKeys k;
            k.node = found->second;
            // Keys kept only while their times increase (a file's repeated or reversed key is
            // dropped), and only finite values.
            auto keep = [&](double t, std::vector<double>& times) {
                const double s = t * tick;
                if (!std::isfinite(s) || (!times.empty() && !(s > times.back()))) return false;
                times.push_back(s);
                return true;
            };
            for (unsigned i = 0; i < ch->mNumPositionKeys; ++i) {
                const glm::vec3 v = vec(ch->mPositionKeys[i].mValue);
                if (std::isfinite(v.x + v.y + v.z) &&
                    keep(ch->mPositionKeys[i].mTime, k.position_times))
                    k.positions.push_back(v);
            }
            for (unsigned i = 0; i < ch->mNumRotationKeys; ++i) {
                const aiQuaternion& q = ch->mRotationKeys[i].mValue;
                if (std::isfinite(q.w + q.x + q.y + q.z) &&
                    q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z > 1e-12f &&
                    keep(ch->mRotationKeys[i].mTime, k.rotation_times))
                    k.rotations.push_back(quat(q));
            }
            for (unsigned i = 0; i < ch->mNumScalingKeys; ++i) {
                const glm::vec3 v = vec(ch->mScalingKeys[i].mValue);
                if (std::isfinite(v.x + v.y + v.z) &&
                    keep(ch->mScalingKeys[i].mTime, k.scale_times))
                    k.scales.push_back(v);
            }
            for (const auto* times : {&k.position_times, &k.rotation_times, &k.scale_times})
                if (!times->empty()) anim.duration = std::max(anim.duration, times->back());
            if (!k.positions.empty() || !k.rotations.empty() || !k.scales.empty())
                anim.channels.push_back(std::move(k));
        }
        // Morph-target weights, by the node whose meshes they blend (assimp names the channel
        // after the node); a key's targets not given keep weight 0.
        for (unsigned c = 0; c < an->mNumMorphMeshChannels; ++c) {
            const aiMeshMorphAnim* ch = an->mMorphMeshChannels[c];
            const auto found = ch ? by_name.find(ch->mName.C_Str()) : by_name.end();
            if (found == by_name.end() || ch->mNumKeys == 0) continue;
            MorphKeys k;
            k.node = found->second;
            for (unsigned i = 0; i < ch->mNumKeys; ++i)
                for (unsigned j = 0; j < ch->mKeys[i].mNumValuesAndWeights; ++j)
                    k.targets = std::max(k.targets, std::min(ch->mKeys[i].mValues[j] + 1, 64u));
            for (unsigned i = 0; i < ch->mNumKeys; ++i) {
                const double t = ch->mKeys[i].mTime * tick;
                if (!std::isfinite(t) || (!k.times.empty() && !(t > k.times.back()))) continue;
                k.times.push_back(t);
                k.weights.resize(k.times.size() * k.targets, 0.0f);
                for (unsigned j = 0; j < ch->mKeys[i].mNumValuesAndWeights; ++j) {
                    const unsigned v = ch->mKeys[i].mValues[j];
                    const double w = ch->mKeys[i].mWeights[j];
                    if (v < k.targets && std::isfinite(w))
                        k.weights[(k.times.size() - 1) * k.targets + v] = static_cast<float>(w);
                }
            }
            if (k.targets == 0 || k.times.empty()) continue;
            anim.duration = std::max(anim.duration, k.times.back());
            anim.morphs.push_back(std::move(k));
        }
        if (!anim.channels.empty() || !anim.morphs.empty()) g.animations.push_back(std::move(anim));
    }
    return g;
}

// The file's lights in world space: placed by the node of the same name (aiLight's position
// and direction are in its frame), the colour times the intensity as assimp gives it. Ambient
// lights (the style's ambient term does that) and area lights are left out.
std::vector<FileLight> file_lights(const aiScene* scene) {
    std::vector<FileLight> out;
    for (unsigned i = 0; i < scene->mNumLights; ++i) {
        const aiLight* l = scene->mLights[i];
        if (!l) continue;
        FileLight fl;
        if (l->mType == aiLightSource_DIRECTIONAL)
            fl.type = FileLight::Type::Directional;
        else if (l->mType == aiLightSource_POINT)
            fl.type = FileLight::Type::Point;
        else if (l->mType == aiLightSource_SPOT)
            fl.type = FileLight::Type::Spot;
        else
            continue;
        const aiMatrix4x4 g = node_world(scene, l->mName);
        const aiVector3D pos = g * l->mPosition;
        aiVector3D dir = aiMatrix3x3(g) * l->mDirection;
        if (fl.type != FileLight::Type::Point) {
            if (!(dir.Length() > 1e-12f)) continue;  // no usable direction
            dir.Normalize();
        }
        fl.name = l->mName.length > 0 ? l->mName.C_Str() : "light" + std::to_string(i);
        fl.position = glm::vec3(pos.x, pos.y, pos.z);
        fl.direction = fl.type == FileLight::Type::Point ? glm::vec3(0.0f, 0.0f, -1.0f)
                                                         : glm::vec3(dir.x, dir.y, dir.z);
        fl.color = glm::max(glm::vec3(l->mColorDiffuse.r, l->mColorDiffuse.g, l->mColorDiffuse.b),
                            glm::vec3(0.0f));
        constexpr float kDeg = 57.29577951308232f;
        fl.outer_cone_deg = std::clamp(l->mAngleOuterCone * kDeg, 0.1f, 89.9f);
        fl.inner_cone_deg = std::clamp(l->mAngleInnerCone * kDeg, 0.0f, fl.outer_cone_deg);
        if (!std::isfinite(fl.position.x + fl.position.y + fl.position.z + fl.color.r + fl.color.g +
                           fl.color.b + fl.outer_cone_deg + fl.inner_cone_deg))
            continue;
        out.push_back(fl);
    }
    return out;
}

// Textures larger than this on either side are read at a reduced size (a box filter), which
// bounds what crosses from the reading child and what the GPU holds.
constexpr int kMaxTextureSide = 4096;

Texture texture_from_image(const image::Image& img, std::string name) {
    int step = 1;
    while (img.width() / step > kMaxTextureSide || img.height() / step > kMaxTextureSide) ++step;
    Texture t;
    t.name = std::move(name);
    t.width = std::max(1, img.width() / step);
    t.height = std::max(1, img.height() / step);
    t.rgba.resize(static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height) * 4);
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            glm::vec4 sum(0.0f);
            for (int j = 0; j < step; ++j)
                for (int i = 0; i < step; ++i) sum += img.clamped(x * step + i, y * step + j);
            sum /= static_cast<float>(step * step);
            std::uint8_t* px = &t.rgba[(static_cast<std::size_t>(y) * t.width + x) * 4];
            for (int c = 0; c < 3; ++c) px[c] = image::linear_to_srgb8(sum[c]);
            px[3] = static_cast<std::uint8_t>(std::lround(std::clamp(sum.a, 0.0f, 1.0f) * 255.0f));
        }
    return t;
}

// The texture a material names: embedded in the file ("*N", or a name the file embeds), or a
// file beside it. A texture that cannot be read is left out with a warning, so the mesh still
// loads (its material keeps its colour).
std::optional<Texture> read_texture(const aiScene* scene, const aiString& ref,
                                    const fs::path& model) {
    const std::string spec = ref.C_Str();
    const std::string where = model.string() + ": texture '" + spec + "'";
    try {
        if (const aiTexture* t = scene->GetEmbeddedTexture(ref.C_Str())) {
            if (t->mHeight == 0) {  // compressed (PNG, JPEG): mWidth bytes
                const std::string_view bytes(reinterpret_cast<const char*>(t->pcData), t->mWidth);
                return texture_from_image(image::decode_image(bytes, where), spec);
            }
            if (t->mWidth > 65536 || t->mHeight > 65536) throw InputError(where, 0, "too large");
            image::Image img(static_cast<int>(t->mWidth), static_cast<int>(t->mHeight));
            for (unsigned y = 0; y < t->mHeight; ++y)
                for (unsigned x = 0; x < t->mWidth; ++x) {
                    const aiTexel& p = t->pcData[y * t->mWidth + x];
                    img.at(static_cast<int>(x), static_cast<int>(y)) =
                        glm::vec4(image::srgb8_to_linear(p.r), image::srgb8_to_linear(p.g),
                                  image::srgb8_to_linear(p.b), p.a / 255.0f);
                }
            return texture_from_image(img, spec);
        }
        fs::path file(spec);
        if (file.is_relative()) file = model.parent_path() / file;
        return texture_from_image(image::read_image(file), spec);
    } catch (const InputError& e) {
        log::warn("{}: texture left out: {}", where, e.what());
    }
    return std::nullopt;
}

// The file's materials: the base colour factor (glTF) or the diffuse colour, the opacity, and
// the base-colour or diffuse texture (each texture read once however many materials use it).
std::shared_ptr<MaterialSet> read_materials(const aiScene* scene, const fs::path& model) {
    auto set = std::make_shared<MaterialSet>();
    std::map<std::string, int> texture_index;
    for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
        const aiMaterial* am = scene->mMaterials[i];
        Material m;
        aiString name;
        if (am && am->Get(AI_MATKEY_NAME, name) == AI_SUCCESS) m.name = name.C_Str();
        if (m.name.empty()) m.name = "material" + std::to_string(i);
        aiColor4D c(1.0f, 1.0f, 1.0f, 1.0f);
        if (am && am->Get(AI_MATKEY_BASE_COLOR, c) != AI_SUCCESS)
            if (am->Get(AI_MATKEY_COLOR_DIFFUSE, c) != AI_SUCCESS) c = aiColor4D(1, 1, 1, 1);
        float opacity = 1.0f;
        if (am && am->Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity < c.a) c.a = opacity;
        m.base_color = glm::clamp(glm::vec4(c.r, c.g, c.b, c.a), glm::vec4(0.0f), glm::vec4(1.0f));
        if (!std::isfinite(m.base_color.r + m.base_color.g + m.base_color.b + m.base_color.a))
            m.base_color = glm::vec4(1.0f);
        aiString ref;
        if (am &&
            (am->GetTexture(aiTextureType_BASE_COLOR, 0, &ref) == AI_SUCCESS ||
             am->GetTexture(aiTextureType_DIFFUSE, 0, &ref) == AI_SUCCESS) &&
            ref.length > 0) {
            auto [it, fresh] = texture_index.try_emplace(ref.C_Str(), -1);
            if (fresh)
                if (auto t = read_texture(scene, ref, model)) {
                    it->second = static_cast<int>(set->textures.size());
                    set->textures.push_back(std::move(*t));
                }
            m.texture = it->second;
            auto wrap = [&](const char* key, unsigned type, unsigned index) {
                int mode = aiTextureMapMode_Wrap;
                am->Get(key, type, index, mode);
                return mode == aiTextureMapMode_Mirror  ? Material::Wrap::Mirror
                       : mode == aiTextureMapMode_Clamp ? Material::Wrap::Clamp
                                                        : Material::Wrap::Repeat;
            };
            const unsigned type = am->GetTextureCount(aiTextureType_BASE_COLOR) > 0
                                      ? aiTextureType_BASE_COLOR
                                      : aiTextureType_DIFFUSE;
            m.wrap_u = wrap(_AI_MATKEY_MAPPINGMODE_U_BASE, type, 0);
            m.wrap_v = wrap(_AI_MATKEY_MAPPINGMODE_V_BASE, type, 0);
        }
        set->materials.push_back(std::move(m));
    }
    return set;
}

// Through the file system, not from memory: glTF buffers, OBJ materials and other side files are
// found next to the main file. Runs in the reading child (import_isolated): the raw mesh only.
TriangleMesh import_with_assimp(const fs::path& path, std::size_t max_triangles) {
    const std::string name = path.string();
    Assimp::Importer importer;
    // Points and lines are removed: depict renders surfaces.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType |
                           aiProcess_ValidateDataStructure | aiProcess_FindDegenerates;
    const aiScene* scene = importer.ReadFile(path.string(), flags);
    if (!scene) {
        std::string why = importer.GetErrorString();
        if (why.empty()) why = "unknown reason";
        throw InputError(name, 0, "not a readable mesh: " + why);
    }
    if (!scene->mRootNode || scene->mNumMeshes == 0)
        throw InputError(name, 0, "empty mesh: the file holds no triangle geometry");
    // The size before any copy: instances of a mesh count each time a node uses it.
    std::size_t total = 0;
    std::function<void(const aiNode*)> count = [&](const aiNode* node) {
        for (unsigned i = 0; i < node->mNumMeshes; ++i)
            if (node->mMeshes[i] < scene->mNumMeshes)
                total += scene->mMeshes[node->mMeshes[i]]->mNumFaces;
        for (unsigned c = 0; c < node->mNumChildren; ++c) count(node->mChildren[c]);
    };
    count(scene->mRootNode);
    check_triangles(total, max_triangles, name);

    TriangleMesh out;
    std::map<const aiNode*, int> node_index;
    auto graph = std::make_shared<NodeGraph>(node_graph(scene, node_index));
    Deformation deform;  // the bones and targets of the meshes met, if any
    struct RawTarget {
        std::size_t first;  // the object's first vertex
        Deformation::Target target;
    };
    std::vector<RawTarget> targets;
    auto to_glm = [](const aiMatrix4x4& t) { return glm::transpose(glm::make_mat4(&t.a1)); };
    // A mesh's bones: each vertex keeps its four heaviest, normalised to sum 1. The offsets
    // take a stored vertex (placed by the mesh's node, `xf`) back to the mesh's space first.
    auto read_bones = [&](const aiMesh* m, const aiMatrix4x4& xf, std::size_t base) {
        const glm::mat4 unplace = glm::inverse(to_glm(xf));
        deform.joints.resize(base + m->mNumVertices, glm::uvec4(0));
        deform.weights.resize(base + m->mNumVertices, glm::vec4(0.0f));
        for (unsigned b = 0; b < m->mNumBones; ++b) {
            const aiBone* bone = m->mBones[b];
            const aiNode* node = bone ? scene->mRootNode->FindNode(bone->mName) : nullptr;
            if (!node) continue;
            const auto id = static_cast<std::uint32_t>(deform.bone_node.size());
            deform.bone_node.push_back(node_index.at(node));
            deform.bone_offset.push_back(to_glm(bone->mOffsetMatrix) * unplace);
            for (unsigned i = 0; i < bone->mNumWeights; ++i) {
                const aiVertexWeight& vw = bone->mWeights[i];
                if (vw.mVertexId >= m->mNumVertices || !(vw.mWeight > 0.0f)) continue;
                glm::vec4& w = deform.weights[base + vw.mVertexId];
                int lightest = 0;
                for (int k = 1; k < 4; ++k)
                    if (w[k] < w[lightest]) lightest = k;
                if (vw.mWeight > w[lightest]) {
                    w[lightest] = vw.mWeight;
                    deform.joints[base + vw.mVertexId][lightest] = id;
                }
            }
        }
        for (std::size_t v = base; v < base + m->mNumVertices; ++v) {
            const float sum = deform.weights[v].x + deform.weights[v].y + deform.weights[v].z +
                              deform.weights[v].w;
            if (sum > 0.0f && std::isfinite(sum))
                deform.weights[v] /= sum;
            else
                deform.weights[v] = glm::vec4(0.0f);
        }
    };
    // A mesh's morph targets (assimp holds each target's vertices, not their offsets), the
    // offsets placed by the mesh's node as its vertices are.
    auto read_targets = [&](const aiMesh* m, const aiMatrix4x4& xf, std::size_t base,
                            std::uint32_t obj) {
        const glm::mat3 place(to_glm(xf));
        for (unsigned a = 0; a < m->mNumAnimMeshes && a < 64; ++a) {
            const aiAnimMesh* am = m->mAnimMeshes[a];
            if (!am || !am->HasPositions() || am->mNumVertices != m->mNumVertices) continue;
            RawTarget t{base, {obj, a, std::isfinite(am->mWeight) ? am->mWeight : 0.0f, {}}};
            t.target.delta.reserve(m->mNumVertices);
            for (unsigned v = 0; v < m->mNumVertices; ++v) {
                const glm::vec3 d = place * (vec(am->mVertices[v]) - vec(m->mVertices[v]));
                t.target.delta.push_back(std::isfinite(d.x + d.y + d.z) ? d : glm::vec3(0.0f));
            }
            targets.push_back(std::move(t));
        }
    };
    std::function<void(const aiNode*, const aiMatrix4x4&)> visit = [&](const aiNode* node,
                                                                       const aiMatrix4x4& parent) {
        aiMatrix4x4 xf = parent * node->mTransformation;
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            if (node->mMeshes[i] >= scene->mNumMeshes) continue;
            const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
            if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
            auto obj = static_cast<std::uint32_t>(out.object_names.size());
            std::string oname = node->mName.length > 0 ? node->mName.C_Str() : "";
            if (m->mName.length > 0)
                oname += (oname.empty() ? "" : "/") + std::string(m->mName.C_Str());
            out.object_names.push_back(oname.empty() ? "object" + std::to_string(obj) : oname);
            graph->object_node.push_back(node_index.at(node));
            out.object_material.push_back(
                m->mMaterialIndex < scene->mNumMaterials ? m->mMaterialIndex : kNoMaterial);
            const aiVector3D* uv = m->HasTextureCoords(0) ? m->mTextureCoords[0] : nullptr;
            if (uv && out.corner_uvs.size() < 3 * out.triangles.size())
                out.corner_uvs.resize(3 * out.triangles.size(), glm::vec2(0.0f));
            auto base = static_cast<std::uint32_t>(out.positions.size());
            const aiColor4D* colors = m->HasVertexColors(0) ? m->mColors[0] : nullptr;
            if (colors && out.attribute.size() < base) out.attribute.resize(base, 0.0f);
            for (unsigned v = 0; v < m->mNumVertices; ++v) {
                aiVector3D p = xf * m->mVertices[v];
                out.positions.emplace_back(p.x, p.y, p.z);
                out.vertex_object.push_back(obj);
                if (colors)  // a user map for X-Toon: the colour's luminance
                    out.attribute.push_back(0.2126f * colors[v].r + 0.7152f * colors[v].g +
                                            0.0722f * colors[v].b);
                else if (!out.attribute.empty())
                    out.attribute.push_back(0.0f);
            }
            if (m->HasBones()) read_bones(m, xf, base);
            if (m->mNumAnimMeshes > 0) read_targets(m, xf, base, obj);
            for (unsigned f = 0; f < m->mNumFaces; ++f) {
                const aiFace& face = m->mFaces[f];
                if (face.mNumIndices != 3) continue;
                out.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1],
                                           base + face.mIndices[2]);
                for (int k = 0; k < 3 && (uv || !out.corner_uvs.empty()); ++k) {
                    const aiVector3D t = uv ? uv[face.mIndices[k]] : aiVector3D(0, 0, 0);
                    out.corner_uvs.emplace_back(std::isfinite(t.x) ? t.x : 0.0f,
                                                std::isfinite(t.y) ? t.y : 0.0f);
                }
            }
        }
        for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], xf);
    };
    visit(scene->mRootNode, aiMatrix4x4());
    if (!deform.bone_node.empty() || !targets.empty()) {
        deform.base = out.positions;
        if (!deform.joints.empty()) {
            deform.joints.resize(out.positions.size(), glm::uvec4(0));
            deform.weights.resize(out.positions.size(), glm::vec4(0.0f));
        }
        for (auto& t : targets) {  // offsets for the whole mesh, 0 off the object
            std::vector<glm::vec3> delta(out.positions.size(), glm::vec3(0.0f));
            std::copy(t.target.delta.begin(), t.target.delta.end(), delta.begin() + t.first);
            t.target.delta = std::move(delta);
            deform.targets.push_back(std::move(t.target));
        }
        out.deformation = std::make_shared<Deformation>(std::move(deform));
    }
    out.cameras = file_cameras(scene, path);
    for (auto& c : out.cameras)
        if (const aiNode* n = scene->mRootNode->FindNode(c.name.c_str())) c.node = node_index.at(n);
    out.lights = file_lights(scene);
    out.nodes = std::move(graph);
    if (scene->mNumMaterials > 0) out.materials = read_materials(scene, path);
    // KHR_texture_transform: the corner coordinates of each object whose material has one.
    const auto transforms = gltf_texture_transforms(path);
    if (!transforms.empty() && !out.corner_uvs.empty() && out.materials)
        for (std::size_t f = 0; f < out.triangles.size(); ++f) {
            const std::uint32_t mat = out.object_material[out.vertex_object[out.triangles[f].x]];
            if (mat >= out.materials->materials.size()) continue;
            const auto found = transforms.find(out.materials->materials[mat].name);
            if (found == transforms.end()) continue;
            for (int k = 0; k < 3; ++k) {
                glm::vec2& uv = out.corner_uvs[3 * f + static_cast<std::size_t>(k)];
                const glm::vec2 t = found->second(glm::vec2(uv.x, 1.0f - uv.y));
                uv = glm::vec2(t.x, 1.0f - t.y);  // back to OpenGL's v up
            }
        }
    if (!out.has_materials()) out.object_material.clear();
    return out;
}

std::string serialize(const TriangleMesh& m) {
    ByteWriter w;
    w.u64(m.positions.size());
    w.bytes(m.positions.data(), m.positions.size() * sizeof(glm::vec3));
    w.u64(m.triangles.size());
    w.bytes(m.triangles.data(), m.triangles.size() * sizeof(glm::uvec3));
    w.u64(m.vertex_object.size());
    w.bytes(m.vertex_object.data(), m.vertex_object.size() * sizeof(std::uint32_t));
    w.u64(m.attribute.size());
    w.bytes(m.attribute.data(), m.attribute.size() * sizeof(float));
    w.u64(m.object_names.size());
    for (const auto& n : m.object_names) w.str(n);
    w.u64(m.cameras.size());
    for (const auto& c : m.cameras) {
        w.str(c.name);
        const float v[16] = {c.orthographic ? 1.0f : 0.0f,
                             c.eye.x,
                             c.eye.y,
                             c.eye.z,
                             c.direction.x,
                             c.direction.y,
                             c.direction.z,
                             c.up.x,
                             c.up.y,
                             c.up.z,
                             c.fov_y_deg,
                             c.aspect,
                             c.near_plane,
                             c.far_plane,
                             c.half_height,
                             0.0f};
        w.bytes(v, sizeof v);
        w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(c.node)));
    }
    w.u64(m.lights.size());
    for (const auto& l : m.lights) {
        w.str(l.name);
        const float v[12] = {static_cast<float>(l.type),
                             l.position.x,
                             l.position.y,
                             l.position.z,
                             l.direction.x,
                             l.direction.y,
                             l.direction.z,
                             l.color.r,
                             l.color.g,
                             l.color.b,
                             l.inner_cone_deg,
                             l.outer_cone_deg};
        w.bytes(v, sizeof v);
    }
    w.u64(m.object_material.size());
    w.bytes(m.object_material.data(), m.object_material.size() * sizeof(std::uint32_t));
    w.u64(m.corner_uvs.size());
    w.bytes(m.corner_uvs.data(), m.corner_uvs.size() * sizeof(glm::vec2));
    const MaterialSet none;
    const MaterialSet& set = m.materials ? *m.materials : none;
    w.u64(set.materials.size());
    for (const auto& mat : set.materials) {
        w.str(mat.name);
        const float v[7] = {mat.base_color.r,
                            mat.base_color.g,
                            mat.base_color.b,
                            mat.base_color.a,
                            static_cast<float>(mat.texture),
                            static_cast<float>(mat.wrap_u),
                            static_cast<float>(mat.wrap_v)};
        w.bytes(v, sizeof v);
    }
    w.u64(set.textures.size());
    for (const auto& t : set.textures) {
        w.str(t.name);
        w.u64(static_cast<std::uint64_t>(t.width));
        w.u64(static_cast<std::uint64_t>(t.height));
        w.u64(t.rgba.size());
        w.bytes(t.rgba.data(), t.rgba.size());
    }
    const NodeGraph no_nodes;
    const NodeGraph& g = m.nodes ? *m.nodes : no_nodes;
    w.u64(g.nodes.size());
    for (const auto& n : g.nodes) {
        w.str(n.name);
        w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(n.parent)));
        w.bytes(glm::value_ptr(n.local), 16 * sizeof(float));
        const float trs[10] = {n.translation.x, n.translation.y, n.translation.z, n.rotation.w,
                               n.rotation.x,    n.rotation.y,    n.rotation.z,    n.scale.x,
                               n.scale.y,       n.scale.z};
        w.bytes(trs, sizeof trs);
    }
    w.u64(g.object_node.size());
    for (int k : g.object_node) w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(k)));
    w.u64(g.animations.size());
    for (const auto& a : g.animations) {
        w.str(a.name);
        w.bytes(&a.duration, sizeof a.duration);
        w.u64(a.in_frames ? 1 : 0);
        w.u64(a.channels.size());
        for (const auto& k : a.channels) {
            w.u64(static_cast<std::uint64_t>(k.node));
            w.u64(k.position_times.size());
            w.bytes(k.position_times.data(), k.position_times.size() * sizeof(double));
            w.bytes(k.positions.data(), k.positions.size() * sizeof(glm::vec3));
            w.u64(k.rotation_times.size());
            w.bytes(k.rotation_times.data(), k.rotation_times.size() * sizeof(double));
            w.bytes(k.rotations.data(), k.rotations.size() * sizeof(glm::quat));
            w.u64(k.scale_times.size());
            w.bytes(k.scale_times.data(), k.scale_times.size() * sizeof(double));
            w.bytes(k.scales.data(), k.scales.size() * sizeof(glm::vec3));
        }
        w.u64(a.morphs.size());
        for (const auto& k : a.morphs) {
            w.u64(static_cast<std::uint64_t>(k.node));
            w.u64(k.targets);
            w.u64(k.times.size());
            w.bytes(k.times.data(), k.times.size() * sizeof(double));
            w.bytes(k.weights.data(), k.weights.size() * sizeof(float));
        }
    }
    const Deformation no_deformation;
    const Deformation& d = m.deformation ? *m.deformation : no_deformation;
    w.u64(d.bone_node.size());
    for (int n : d.bone_node) w.u64(static_cast<std::uint64_t>(n));
    w.bytes(d.bone_offset.data(), d.bone_offset.size() * sizeof(glm::mat4));
    w.u64(d.joints.size());
    w.bytes(d.joints.data(), d.joints.size() * sizeof(glm::uvec4));
    w.bytes(d.weights.data(), d.weights.size() * sizeof(glm::vec4));
    w.u64(d.targets.size());
    for (const auto& t : d.targets) {
        w.u64(t.object);
        w.u64(t.index);
        w.bytes(&t.weight, sizeof t.weight);
        w.bytes(t.delta.data(), t.delta.size() * sizeof(glm::vec3));
    }
    return w.take();
}

// The node graph serialize() wrote (null when the file had no nodes), every index checked.
std::shared_ptr<const NodeGraph> read_node_graph(ByteReader& r, std::size_t size,
                                                 std::size_t objects) {
    auto g = std::make_shared<NodeGraph>();
    const auto nodes = r.u64();
    if (nodes > size / 64) throw std::runtime_error("bad node count");
    auto index = [](std::uint64_t v, std::size_t n, const char* what) {
        const auto i = static_cast<std::int64_t>(v);
        if (i < -1 || i >= static_cast<std::int64_t>(n)) throw std::runtime_error(what);
        return static_cast<int>(i);
    };
    for (unsigned long long i = 0; i < nodes; ++i) {
        Node n;
        n.name = r.str();
        n.parent = index(r.u64(), i, "bad node parent");  // parents come first
        std::vector<float> v;
        r.array(v, 26);
        n.local = glm::make_mat4(v.data());
        n.translation = {v[16], v[17], v[18]};
        n.rotation = glm::quat(v[19], v[20], v[21], v[22]);
        n.scale = {v[23], v[24], v[25]};
        g->nodes.push_back(std::move(n));
    }
    const auto object_nodes = r.u64();
    if (object_nodes != 0 && object_nodes != objects) throw std::runtime_error("bad object nodes");
    for (unsigned long long i = 0; i < object_nodes; ++i)
        g->object_node.push_back(index(r.u64(), g->nodes.size(), "bad object node"));
    const auto animations = r.u64();
    if (animations > size / 16) throw std::runtime_error("bad animation count");
    for (unsigned long long a = 0; a < animations; ++a) {
        NodeAnimation an;
        an.name = r.str();
        std::vector<double> d;
        r.array(d, 1);
        an.duration = d[0];
        an.in_frames = r.u64() != 0;
        const auto channels = r.u64();
        if (channels > size / 32) throw std::runtime_error("bad channel count");
        for (unsigned long long c = 0; c < channels; ++c) {
            NodeKeys k;
            k.node = index(r.u64(), g->nodes.size(), "bad channel node");
            if (k.node < 0) throw std::runtime_error("bad channel node");
            r.array(k.position_times, r.u64());
            r.array(k.positions, k.position_times.size());
            r.array(k.rotation_times, r.u64());
            r.array(k.rotations, k.rotation_times.size());
            r.array(k.scale_times, r.u64());
            r.array(k.scales, k.scale_times.size());
            an.channels.push_back(std::move(k));
        }
        const auto morphs = r.u64();
        if (morphs > size / 32) throw std::runtime_error("bad morph channel count");
        for (unsigned long long c = 0; c < morphs; ++c) {
            MorphKeys k;
            k.node = index(r.u64(), g->nodes.size(), "bad morph channel node");
            if (k.node < 0) throw std::runtime_error("bad morph channel node");
            const auto targets = r.u64();
            if (targets == 0 || targets > 64) throw std::runtime_error("bad morph target count");
            k.targets = static_cast<std::uint32_t>(targets);
            r.array(k.times, r.u64());
            r.array(k.weights, k.times.size() * k.targets);
            an.morphs.push_back(std::move(k));
        }
        g->animations.push_back(std::move(an));
    }
    if (g->nodes.empty()) return nullptr;
    return g;
}

// The deformation serialize() wrote (null when nothing deforms), every index checked.
std::shared_ptr<const Deformation> read_deformation(ByteReader& r, std::size_t size,
                                                    const TriangleMesh& m, const NodeGraph* g) {
    auto d = std::make_shared<Deformation>();
    const auto bones = r.u64();
    if (bones > size / 64) throw std::runtime_error("bad bone count");
    for (unsigned long long b = 0; b < bones; ++b) {
        const auto n = r.u64();
        if (!g || n >= g->nodes.size()) throw std::runtime_error("bad bone node");
        d->bone_node.push_back(static_cast<int>(n));
    }
    r.array(d->bone_offset, bones);
    const auto skinned = r.u64();
    if (skinned != 0 && (skinned != m.positions.size() || bones == 0))
        throw std::runtime_error("bad skin");
    r.array(d->joints, skinned);
    r.array(d->weights, skinned);
    for (const auto& j : d->joints)
        for (int k = 0; k < 4; ++k)
            if (j[k] >= std::max<std::uint64_t>(bones, 1)) throw std::runtime_error("bad joint");
    const auto targets = r.u64();
    if (targets > size / 16) throw std::runtime_error("bad target count");
    for (unsigned long long t = 0; t < targets; ++t) {
        Deformation::Target target;
        const auto object = r.u64(), index = r.u64();
        if (object >= m.object_names.size() || index >= 64)
            throw std::runtime_error("bad target object");
        target.object = static_cast<std::uint32_t>(object);
        target.index = static_cast<std::uint32_t>(index);
        std::vector<float> w;
        r.array(w, 1);
        target.weight = w[0];
        r.array(target.delta, m.positions.size());
        d->targets.push_back(std::move(target));
    }
    if (bones == 0 && targets == 0) return nullptr;
    d->base = m.positions;
    return d;
}

// Every count is checked against the bytes received before anything is allocated.
TriangleMesh deserialize(const std::string& bytes, const std::string& name) {
    TriangleMesh m;
    try {
        ByteReader r(bytes);
        r.array(m.positions, r.u64());
        r.array(m.triangles, r.u64());
        r.array(m.vertex_object, r.u64());
        r.array(m.attribute, r.u64());
        const auto objects = r.u64();
        if (objects > bytes.size() / 8) throw std::runtime_error("bad object count");
        for (unsigned long long i = 0; i < objects; ++i) m.object_names.push_back(r.str());
        const auto cameras = r.u64();
        if (cameras > bytes.size() / 64) throw std::runtime_error("bad camera count");
        for (unsigned long long i = 0; i < cameras; ++i) {
            FileCamera c;
            c.name = r.str();
            std::vector<float> v;
            r.array(v, 16);
            c.orthographic = v[0] != 0.0f;
            c.eye = {v[1], v[2], v[3]};
            c.direction = {v[4], v[5], v[6]};
            c.up = {v[7], v[8], v[9]};
            c.fov_y_deg = v[10], c.aspect = v[11], c.near_plane = v[12], c.far_plane = v[13];
            c.half_height = v[14];
            c.node = static_cast<int>(static_cast<std::int64_t>(r.u64()));
            m.cameras.push_back(std::move(c));
        }
        const auto lights = r.u64();
        if (lights > bytes.size() / 48) throw std::runtime_error("bad light count");
        for (unsigned long long i = 0; i < lights; ++i) {
            FileLight l;
            l.name = r.str();
            std::vector<float> v;
            r.array(v, 12);
            l.type = v[0] == 0.0f   ? FileLight::Type::Directional
                     : v[0] == 2.0f ? FileLight::Type::Spot
                                    : FileLight::Type::Point;
            l.position = {v[1], v[2], v[3]};
            l.direction = {v[4], v[5], v[6]};
            l.color = {v[7], v[8], v[9]};
            l.inner_cone_deg = v[10], l.outer_cone_deg = v[11];
            m.lights.push_back(std::move(l));
        }
        r.array(m.object_material, r.u64());
        r.array(m.corner_uvs, r.u64());
        auto set = std::make_shared<MaterialSet>();
        const auto materials = r.u64();
        if (materials > bytes.size() / 36) throw std::runtime_error("bad material count");
        for (unsigned long long i = 0; i < materials; ++i) {
            Material mat;
            mat.name = r.str();
            std::vector<float> v;
            r.array(v, 7);
            mat.base_color = {v[0], v[1], v[2], v[3]};
            mat.texture = static_cast<int>(v[4]);
            auto wrap = [](float w) {
                return w == 1.0f   ? Material::Wrap::Mirror
                       : w == 2.0f ? Material::Wrap::Clamp
                                   : Material::Wrap::Repeat;
            };
            mat.wrap_u = wrap(v[5]), mat.wrap_v = wrap(v[6]);
            set->materials.push_back(std::move(mat));
        }
        const auto textures = r.u64();
        if (textures > bytes.size() / 32) throw std::runtime_error("bad texture count");
        for (unsigned long long i = 0; i < textures; ++i) {
            Texture t;
            t.name = r.str();
            const auto w = r.u64(), h = r.u64();
            if (w == 0 || h == 0 || w > 65536 || h > 65536)
                throw std::runtime_error("bad texture size");
            r.array(t.rgba, r.u64());
            if (t.rgba.size() != w * h * 4) throw std::runtime_error("bad texture data");
            t.width = static_cast<int>(w), t.height = static_cast<int>(h);
            set->textures.push_back(std::move(t));
        }
        for (const auto& mat : set->materials)
            if (mat.texture < -1 || mat.texture >= static_cast<int>(set->textures.size()))
                throw std::runtime_error("bad texture index");
        if (!set->materials.empty()) m.materials = std::move(set);
        m.nodes = read_node_graph(r, bytes.size(), m.object_names.size());
        m.deformation = read_deformation(r, bytes.size(), m, m.nodes.get());
        for (const auto& c : m.cameras)
            if (c.node < -1 || (c.node >= 0 && (!m.nodes || static_cast<std::size_t>(c.node) >=
                                                                m.nodes->nodes.size())))
                throw std::runtime_error("bad camera node");
        if (!r.done()) throw std::runtime_error("trailing bytes");
    } catch (const std::runtime_error& e) {
        throw InputError(name, 0, std::string("not a readable mesh: ") + e.what());
    }
    if (m.vertex_object.size() != m.positions.size() ||
        (!m.attribute.empty() && m.attribute.size() != m.positions.size()))
        throw InputError(name, 0, "not a readable mesh: inconsistent vertex data");
    for (std::uint32_t o : m.vertex_object)
        if (o >= m.object_names.size())
            throw InputError(name, 0, "not a readable mesh: bad object id");
    if (!m.corner_uvs.empty() && m.corner_uvs.size() != 3 * m.triangles.size())
        throw InputError(name, 0, "not a readable mesh: inconsistent texture coordinates");
    const std::size_t material_count = m.materials ? m.materials->materials.size() : 0;
    if (!m.object_material.empty() && m.object_material.size() != m.object_names.size())
        throw InputError(name, 0, "not a readable mesh: inconsistent materials");
    for (std::uint32_t k : m.object_material)
        if (k != kNoMaterial && k >= material_count)
            throw InputError(name, 0, "not a readable mesh: bad material index");
    return m;
}

std::size_t default_memory_limit() {
    if (sanitized_build()) return 0;
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    const std::size_t physical =
        pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page)
                              : std::size_t{8} << 30;
    return std::max<std::size_t>(physical / 4 * 3, std::size_t{2} << 30);
}

// assimp in a child process under the limits: its loops, aborts and memory blow-ups on damaged
// files (PLY readers spinning on a truncated ASCII file, a triangulation assertion) end there.
TriangleMesh import_isolated(const fs::path& path, std::uintmax_t size, const MeshLimits& lim) {
    const std::string name = path.string();
    IsolateLimits il;
    il.seconds =
        lim.seconds_per_100mb * std::max(1.0, std::ceil(static_cast<double>(size) / 100e6));
    il.bytes = lim.memory_bytes;
    if (il.bytes == 0 || sanitized_build()) il.bytes = default_memory_limit();
    std::string bytes;
    try {
        bytes = run_isolated(
            [&] {
                try {
                    return std::string(1, 'M') +
                           serialize(import_with_assimp(path, lim.max_triangles));
                } catch (const InputError& e) {
                    return std::string(1, 'I') + e.reason();
                }
            },
            il);
    } catch (const IsolateError& e) {
        std::string why = e.what();
        if (e.kind() == IsolateError::Kind::Timeout)
            why = "reading " + why + " (the limit for a file of " + std::to_string(size) +
                  " bytes: " + std::to_string(static_cast<int>(lim.seconds_per_100mb)) +
                  " s per 100 MB)";
        throw InputError(name, 0, "not a readable mesh: " + why);
    }
    if (bytes.empty()) throw InputError(name, 0, "not a readable mesh: no result");
    if (bytes[0] == 'I') throw InputError(name, 0, bytes.substr(1));
    return deserialize(bytes.substr(1), name);
}

bool looks_like_positions_cells(const std::string& text) {
    return text.find("positions") != std::string::npos && text.find("cells") != std::string::npos &&
           (text.find("exports") != std::string::npos || text.find('{') < 16);
}

}  // namespace

TriangleMesh parse_positions_cells(const std::string& text, const std::string& name) {
    // Either JSON {"positions": [...], "cells": [...]} or the CommonJS module the npm package
    // ships: exports.positions=[...]; exports.cells=[...] (each array is JSON).
    nlohmann::json positions, cells;
    auto parse_array = [&](const char* key) {
        std::size_t at = text.find(std::string("exports.") + key);
        if (at == std::string::npos) at = text.find(std::string("\"") + key + "\"");
        if (at == std::string::npos)
            throw InputError(name, 0, std::string("no '") + key + "' array");
        std::size_t open = text.find('[', at);
        if (open == std::string::npos)
            throw InputError(name, line_of(text, at), std::string("'") + key + "' is not an array");
        int depth = 0;
        std::size_t close = open;
        for (; close < text.size(); ++close) {
            if (text[close] == '[')
                ++depth;
            else if (text[close] == ']' && --depth == 0)
                break;
        }
        if (close >= text.size())
            throw InputError(name, line_of(text, open),
                             std::string("unterminated '") + key + "' array");
        try {
            return nlohmann::json::parse(text.begin() + static_cast<long>(open),
                                         text.begin() + static_cast<long>(close) + 1);
        } catch (const nlohmann::json::parse_error& e) {
            throw InputError(name, line_of(text, open + e.byte),
                             std::string("bad '") + key + "' array: " + e.what());
        } catch (const nlohmann::json::exception& e) {  // e.g. a number out of range
            throw InputError(name, line_of(text, open),
                             std::string("bad '") + key + "' array: " + e.what());
        }
    };
    positions = parse_array("positions");
    cells = parse_array("cells");
    TriangleMesh m;
    m.object_names = {fs::path(name).stem().string()};
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const auto& p = positions[i];
        if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
            !p[2].is_number())
            throw InputError(name, 0, "positions[" + std::to_string(i) + "] is not 3 numbers");
        m.positions.emplace_back(p[0].get<float>(), p[1].get<float>(), p[2].get<float>());
        m.vertex_object.push_back(0);
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto& c = cells[i];
        if (!c.is_array() || c.size() < 3)
            throw InputError(name, 0, "cells[" + std::to_string(i) + "] is not a polygon");
        std::vector<std::uint32_t> idx;
        for (const auto& v : c) {
            if (!v.is_number_integer() || v.get<long long>() < 0 ||
                v.get<long long>() >= static_cast<long long>(m.positions.size()))
                throw InputError(name, 0,
                                 "cells[" + std::to_string(i) + "] has a bad vertex index");
            idx.push_back(v.get<std::uint32_t>());
        }
        for (std::size_t k = 1; k + 1 < idx.size(); ++k)
            m.triangles.emplace_back(idx[0], idx[k], idx[k + 1]);
    }
    return finish(std::move(m), name);
}

TriangleMesh load_mesh(const std::string& spec, const MeshLimits& limits) {
    if (spec.rfind("builtin:", 0) == 0) return builtin_mesh(spec.substr(8));
    fs::path path(spec);
    const std::string ext = lower_extension(path);
    std::error_code ec;
    auto size = std::filesystem::file_size(path, ec);
    if (ext == ".js" || ext == ".json" || ext.empty()) {
        std::string bytes = read_file(path);
        if (bytes.empty()) throw InputError(spec, 0, "empty file (0 bytes), not a mesh");
        if (ext != "" || looks_like_positions_cells(bytes)) {
            TriangleMesh m = parse_positions_cells(bytes, spec);
            check_triangles(m.triangles.size(), limits.max_triangles, spec);
            return m;
        }
    } else if (ec) {
        read_file(path);  // throws the right error for a missing file or a folder
    } else if (size == 0) {
        throw InputError(spec, 0, "empty file (0 bytes), not a mesh");
    }
    protect_input(path);
    TriangleMesh m = import_isolated(path, ec ? 0 : size, limits);
    check_triangles(m.triangles.size(), limits.max_triangles, spec);
    return finish(std::move(m), spec);
}

}  // namespace depict::mesh
