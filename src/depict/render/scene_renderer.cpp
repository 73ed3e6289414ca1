#include "depict/render/scene_renderer.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "depict/core/binary.h"
#include "depict/core/check.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/parallel.h"
#include "depict/core/progress.h"
#include "depict/gl/context.h"
#include "depict/gl/framebuffer.h"
#include "depict/gl/mesh_buffer.h"
#include "depict/gl/program.h"
#include "depict/gl/shader_source.h"
#include "depict/image/draw.h"
#include "depict/render/frame.h"

namespace depict::render {
namespace {

// Chebyshev distance (pixels) to the nearest pixel where `cov` > 0, capped at cap: two
// chamfer passes.
std::vector<int> distance_to(const std::vector<float>& cov, int w, int h, int cap) {
    std::vector<int> d(cov.size());
    for (std::size_t i = 0; i < cov.size(); ++i) d[i] = cov[i] > 0.0f ? 0 : cap;
    auto at = [&](int x, int y) -> int& { return d[static_cast<std::size_t>(y) * w + x]; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int& v = at(x, y);
            if (x > 0) v = std::min(v, at(x - 1, y) + 1);
            if (y > 0) {
                v = std::min(v, at(x, y - 1) + 1);
                if (x > 0) v = std::min(v, at(x - 1, y - 1) + 1);
                if (x + 1 < w) v = std::min(v, at(x + 1, y - 1) + 1);
            }
        }
    for (int y = h - 1; y >= 0; --y)
        for (int x = w - 1; x >= 0; --x) {
            int& v = at(x, y);
            if (x + 1 < w) v = std::min(v, at(x + 1, y) + 1);
            if (y + 1 < h) {
                v = std::min(v, at(x, y + 1) + 1);
                if (x + 1 < w) v = std::min(v, at(x + 1, y + 1) + 1);
                if (x > 0) v = std::min(v, at(x - 1, y + 1) + 1);
            }
        }
    return d;
}

}  // namespace

int default_halo_px(int width, int height) {
    return std::max(3, static_cast<int>(std::lround(0.015 * std::min(width, height))));
}

image::Image composite_styles(const std::vector<image::Image>& pictures,
                              const std::vector<std::vector<float>>& coverage,
                              const scene::StyleAssignment& a, int halo_px) {
    DEPICT_CHECK(!pictures.empty() && pictures.size() == a.styles.size());
    DEPICT_CHECK(coverage.size() == a.groups.size());
    const int w = pictures.front().width(), h = pictures.front().height();
    const std::size_t n = pictures.front().pixel_count();
    for (const auto& p : pictures) DEPICT_CHECK(p.pixel_count() == n);
    for (const auto& c : coverage) DEPICT_CHECK(c.size() == n);
    // Where nothing covers a pixel: the group nearest within the halo, the highest layer first,
    // then the nearest, then the first; beyond every halo, the lowest layer's first group.
    const int cap = halo_px + 1;
    std::vector<std::vector<int>> dist(coverage.size());
    parallel_for(0, coverage.size(),
                 [&](std::size_t g) { dist[g] = distance_to(coverage[g], w, h, cap); });
    std::size_t bottom = 0;
    for (std::size_t g = 1; g < a.groups.size(); ++g)
        if (a.groups[g].layer < a.groups[bottom].layer) bottom = g;

    image::Image out(w, h, glm::vec4(0.0f));
    glm::vec4* dst = out.data();
    // Rows in parallel: each pixel is its own (the same bytes whatever the threads).
    parallel_for(
        0, static_cast<std::size_t>(h),
        [&](std::size_t row) {
            for (std::size_t i = row * static_cast<std::size_t>(w);
                 i < (row + 1) * static_cast<std::size_t>(w); ++i) {
                glm::vec4 sum(0.0f);
                float covered = 0.0f;
                for (std::size_t g = 0; g < a.groups.size(); ++g) {
                    const float c = coverage[g][i];
                    if (c <= 0.0f) continue;
                    const glm::vec4 p = pictures[a.groups[g].style].data()[i];
                    sum += c * glm::vec4(glm::vec3(p) * p.a, p.a);
                    covered += c;
                }
                if (covered < 1.0f) {
                    std::size_t owner = bottom;
                    int best_layer = std::numeric_limits<int>::min(), best_d = cap;
                    for (std::size_t g = 0; g < a.groups.size(); ++g) {
                        const int dg = dist[g][i];
                        if (dg > halo_px) continue;
                        const int lg = a.groups[g].layer;
                        if (lg > best_layer || (lg == best_layer && dg < best_d)) {
                            owner = g;
                            best_layer = lg;
                            best_d = dg;
                        }
                    }
                    const glm::vec4 p = pictures[a.groups[owner].style].data()[i];
                    sum += (1.0f - std::min(covered, 1.0f)) * glm::vec4(glm::vec3(p) * p.a, p.a);
                }
                dst[i] = sum;
            }
        },
        16);
    image::unpremultiply(out);
    return out;
}

struct CoverageRenderer::Impl {
    gl::Program program{{"coverage.vert", "coverage.frag"}, gl::embedded_shader_sources()};
    gl::MeshBuffer mesh;
    std::unique_ptr<gl::Framebuffer> msaa, resolved;
    ObjectPoses poses;
    unsigned groups_buffer = 0;
    int objects = 0;
    std::size_t groups = 0;
    scene::Style lights;  // the uniforms' source (no light is used)
    image::Image read;
    explicit Impl(const mesh::TriangleMesh& m) : mesh(m) {}
    ~Impl() {
        if (groups_buffer != 0) glDeleteBuffers(1, &groups_buffer);
    }
};

CoverageRenderer::CoverageRenderer(const mesh::TriangleMesh& mesh,
                                   const scene::StyleAssignment& assignment, int width, int height)
    : impl_(std::make_unique<Impl>(mesh)), width_(width), height_(height) {
    Impl& c = *impl_;
    int samples = 1;
    for (const auto& s : assignment.styles) samples = std::max(samples, s.samples);
    c.msaa = std::make_unique<gl::Framebuffer>(width, height, std::vector<unsigned>{GL_RGBA16F},
                                               true, samples);
    c.resolved = std::make_unique<gl::Framebuffer>(width, height, std::vector<unsigned>{GL_RGBA16F},
                                                   false, 1);
    std::vector<std::uint32_t> groups = assignment.object_group;
    if (groups.empty()) groups.push_back(0);
    c.objects = static_cast<int>(groups.size());
    c.groups = assignment.groups.size();
    glCreateBuffers(1, &c.groups_buffer);
    glNamedBufferData(c.groups_buffer, static_cast<GLsizeiptr>(groups.size() * 4), groups.data(),
                      GL_STATIC_DRAW);
    coverage_.assign(c.groups, std::vector<float>(static_cast<std::size_t>(width) * height, 0.0f));
}

CoverageRenderer::~CoverageRenderer() = default;

void CoverageRenderer::set_vertices(const std::vector<glm::vec3>& positions,
                                    const std::vector<glm::vec3>& normals) {
    impl_->mesh.update_vertices(positions, normals);
}

const std::vector<std::vector<float>>& CoverageRenderer::draw(
    const scene::Camera& cam, const std::vector<glm::mat4>& models) {
    Impl& c = *impl_;
    c.program.use();
    set_view_and_lights(c.program, cam, c.lights,
                        static_cast<float>(width_) / static_cast<float>(height_));
    if (models.empty())
        c.poses.clear();
    else
        c.poses.set(models);
    c.poses.bind(c.program);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, c.groups_buffer);
    c.program.set("u_objects", c.objects);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    for (std::size_t first = 0; first < c.groups; first += 4) {
        c.msaa->bind();
        c.msaa->clear(0, glm::vec4(0.0f));
        c.msaa->clear_depth();
        c.program.set("u_first_group", static_cast<int>(first));
        c.mesh.draw();
        c.msaa->resolve(*c.resolved);
        c.resolved->read_into(0, c.read);
        const glm::vec4* px = c.read.data();
        const std::size_t groups = std::min<std::size_t>(4, c.groups - first);
        parallel_for(
            0, static_cast<std::size_t>(height_),
            [&](std::size_t y) {
                const std::size_t row = y * static_cast<std::size_t>(width_);
                for (std::size_t k = 0; k < groups; ++k) {
                    float* cov = coverage_[first + k].data() + row;
                    for (std::size_t x = 0; x < static_cast<std::size_t>(width_); ++x)
                        cov[x] = std::clamp(px[row + x][static_cast<int>(k)], 0.0f, 1.0f);
                }
            },
            16);
    }
    gl::check_error("drawing the styles' coverage");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return coverage_;
}

SceneRenderer::SceneRenderer(const mesh::TriangleMesh& mesh,
                             const scene::StyleAssignment& assignment, std::uint64_t seed,
                             int width, int height, const scene::Shot& shot, Timing timing)
    : assignment_(assignment),
      halo_px_(assignment.halo_px > 0 ? assignment.halo_px : default_halo_px(width, height)) {
    DEPICT_CHECK(!assignment_.styles.empty() && !assignment_.groups.empty());
    for (const auto& style : assignment_.styles)
        sequences_.push_back(
            std::make_unique<SequenceRenderer>(mesh, style, seed, width, height, shot, timing));
    if (composited())
        coverage_ = std::make_unique<CoverageRenderer>(mesh, assignment_, width, height);
}

SceneRenderer::~SceneRenderer() = default;

const std::vector<std::vector<float>>& SceneRenderer::coverage() const {
    static const std::vector<std::vector<float>> none;
    return coverage_ ? coverage_->coverage() : none;
}

int SceneRenderer::start_at(int first, const std::string& state) {
    if (sequences_.size() == 1) return sequences_.front()->start_at(first, state);
    if (!state.empty()) load_state(state);
    return frames_before(next_frame(), first, state);
}

namespace {
constexpr std::string_view kSceneMagic = "depict-scene-state\n";
}

void SceneRenderer::save_state(const std::string& path) const {
    if (sequences_.size() == 1) return sequences_.front()->save_state(path);
    ByteWriter w;
    w.put(static_cast<std::uint32_t>(sequences_.size()));
    for (std::size_t k = 0; k < sequences_.size(); ++k) {
        w.put(std::string_view(assignment_.style_names[k]));
        w.put(std::string_view(sequences_[k]->state_bytes(path)));
    }
    std::string bytes(kSceneMagic);
    bytes += w.bytes();
    append_checksum(bytes);
    write_file_atomic(path, bytes);
}

void SceneRenderer::load_state(const std::string& path) {
    if (sequences_.size() == 1) return sequences_.front()->load_state(path);
    const std::string bytes = read_file(path);
    if (bytes.size() < kSceneMagic.size() + 8 ||
        bytes.compare(0, kSceneMagic.size(), kSceneMagic) != 0)
        throw InputError(path, 0,
                         "not the render state of a scene of several styles (saved by "
                         "--save-state of a scene document)");
    if (!checksum_matches(bytes))
        throw InputError(path, 0, "a damaged render state (its checksum differs)");
    ByteReader in(
        std::string_view(bytes).substr(kSceneMagic.size(), bytes.size() - kSceneMagic.size() - 8),
        path);
    const auto count = in.get<std::uint32_t>();
    std::vector<std::pair<std::string, std::string>> parts;
    for (std::uint32_t k = 0; k < count && k < 4096; ++k) {
        std::string name = in.get_string();
        parts.emplace_back(std::move(name), in.get_string());
    }
    if (!in.done()) in.fail("bytes after the scene's render states");
    std::vector<std::string> names;
    for (const auto& p : parts) names.push_back(p.first);
    if (names != assignment_.style_names) {
        auto join = [](const std::vector<std::string>& v) {
            std::string s;
            for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
            return s;
        };
        throw InputError(path, 0,
                         "this render state was saved for a scene of other styles (" + join(names) +
                             ", here " + join(assignment_.style_names) + ")");
    }
    for (std::size_t k = 0; k < parts.size(); ++k) {
        try {
            sequences_[k]->load_state_bytes(parts[k].second, path);
        } catch (const InputError& e) {
            throw InputError(path, 0, "style '" + parts[k].first + "': " + e.reason());
        }
    }
}

double SceneRenderer::replay_to(int frame, Progress* progress) {
    double secs = 0.0;
    for (std::size_t k = 0; k < sequences_.size(); ++k)
        secs += sequences_[k]->replay_to(frame, k == 0 ? progress : nullptr);
    return secs;
}

image::Image SceneRenderer::render_next(FramePasses* passes) {
    if (!composited()) return sequences_.front()->render_next(passes);
    if (passes)
        throw InputError(
            "--passes: a scene of several styles is one composited picture (its passes are "
            "each style's: render the styles one at a time for passes)");
    const int frame = next_frame();
    std::vector<image::Image> pictures;
    for (auto& s : sequences_) pictures.push_back(s->render_next(nullptr));
    const scene::Shot& s = shot();
    if (const auto pose = s.deformed(frame))
        coverage_->set_vertices(pose->local, pose->local_normals);
    return composite_styles(pictures, coverage_->draw(s.camera(frame), s.models(frame)),
                            assignment_, halo_px_);
}

}  // namespace depict::render
