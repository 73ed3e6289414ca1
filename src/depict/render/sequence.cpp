#include "depict/render/sequence.h"

#include <fmt/format.h>

#include <chrono>
#include <cstring>
#include <filesystem>

#include "depict/core/binary.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/progress.h"

namespace depict::render {

namespace {

constexpr std::string_view kMagic = "depict-state\n";
constexpr std::uint32_t kFormat = 2;  // 2: the frame before a key frame (on twos)

std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

int parse_frame(const std::string& s, const char* option, const std::string& spec) {
    long v = 0;
    bool ok = !s.empty() && s.size() <= 9;
    for (char c : s) {
        ok = ok && c >= '0' && c <= '9';
        if (ok) v = 10 * v + (c - '0');
    }
    if (!ok)
        throw InputError(fmt::format("{}: '{}' is not a frame number (in '{}')", option, s, spec));
    return static_cast<int>(v);
}

}  // namespace

FrameRange FrameRange::parse(const std::string& spec, int frames, const char* option) {
    FrameRange r{0, frames - 1};
    const std::size_t colon = spec.find(':');
    if (colon == std::string::npos) {
        r.first = r.last = parse_frame(spec, option, spec);
    } else {
        if (spec.find(':', colon + 1) != std::string::npos)
            throw InputError(fmt::format("{}: '{}' is not A:B", option, spec));
        const std::string a = spec.substr(0, colon), b = spec.substr(colon + 1);
        if (!a.empty()) r.first = parse_frame(a, option, spec);
        if (!b.empty()) r.last = parse_frame(b, option, spec);
    }
    if (r.first > r.last)
        throw InputError(fmt::format("{}: '{}' ends before it begins", option, spec));
    if (r.last >= frames)
        throw InputError(fmt::format("{}: '{}' goes past the last frame, {} (--frames {})", option,
                                     spec, frames - 1, frames));
    return r;
}

std::uint64_t mesh_fingerprint(const mesh::TriangleMesh& m) {
    Fnv1a h;
    h.add_all(m.positions);
    h.add_all(m.normals);
    h.add_all(m.triangles);
    h.add_all(m.vertex_object);
    h.add(m.object_names.size());
    return h.value();
}

std::uint64_t style_fingerprint(const scene::Style& s) {
    Fnv1a h;
    h.add(std::string_view(s.shading));
    h.add(s.samples);
    h.add(std::string_view(s.doc.dump()));
    return h.value();
}

Timing Timing::parse(const std::string& spec, const char* option) {
    auto one = [&](const std::string& item, int& on, bool& automatic) {
        if (item == "auto") {
            automatic = true;
            return;
        }
        if (item.size() != 1 || item[0] < '1' || item[0] > '8')
            throw InputError(fmt::format(
                "{}: '{}' is not a timing: 1 … 8 (re-lay the marks every N frames), auto, or a "
                "list for the shots of a sequence such as 2,1@48",
                option, item));
        on = item[0] - '0';
    };
    Timing t;
    std::size_t start = 0;
    bool first = true;
    while (true) {
        std::size_t comma = spec.find(',', start);
        const std::string item =
            spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (first) {
            one(item, t.on, t.automatic);
            first = false;
        } else {
            const std::size_t at = item.find('@');
            if (at == std::string::npos)
                throw InputError(
                    fmt::format("{}: '{}' in '{}' needs the frame its shot starts at: TIMING@FRAME",
                                option, item, spec));
            Change c;
            one(item.substr(0, at), c.on, c.automatic);
            c.from = parse_frame(item.substr(at + 1), option, spec);
            const int before = t.changes.empty() ? 0 : t.changes.back().from;
            if (c.from <= before)
                throw InputError(fmt::format(
                    "{}: the shots of '{}' must start at increasing frames after 0", option, spec));
            t.changes.push_back(c);
        }
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return t;
}

std::string Timing::describe() const {
    std::string s = automatic ? "auto" : std::to_string(on);
    for (const Change& c : changes)
        s += fmt::format(",{}@{}", c.automatic ? "auto" : std::to_string(c.on), c.from);
    return s;
}

std::vector<bool> key_frames(const scene::Shot& shot, const mesh::TriangleMesh& mesh,
                             const Timing& timing, int width, int height) {
    std::vector<bool> keys(static_cast<std::size_t>(std::max(shot.frames, 0)), false);
    if (keys.empty()) return keys;
    for (const Timing::Change& c : timing.changes)
        if (c.from >= shot.frames)
            throw InputError(
                fmt::format("--on '{}': a shot starting at frame {}, past the last "
                            "frame, {}",
                            timing.describe(), c.from, shot.frames - 1));
    // The corners of each object's bounding box, where the frame's camera and poses put them
    // on screen (on auto).
    const std::vector<mesh::Bounds> bounds = mesh::object_bounds(mesh);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    auto screen = [&](int i) {
        const scene::Camera cam = shot.camera(i);
        const glm::mat4 vp = cam.projection(aspect) * cam.view();
        const std::vector<glm::mat4> models = shot.models(i);
        std::vector<glm::vec2> pts;
        for (std::size_t k = 0; k < bounds.size(); ++k) {
            const glm::mat4 m = k < models.size() ? models[k] : glm::mat4(1.0f);
            for (int c = 0; c < 8; ++c) {
                const glm::vec3 p((c & 1) ? bounds[k].max.x : bounds[k].min.x,
                                  (c & 2) ? bounds[k].max.y : bounds[k].min.y,
                                  (c & 4) ? bounds[k].max.z : bounds[k].min.z);
                const glm::vec4 q = vp * (m * glm::vec4(p, 1.0f));
                const float w = std::max(std::abs(q.w), 1e-6f);
                pts.emplace_back(0.5f * q.x / w * static_cast<float>(width),
                                 0.5f * q.y / w * static_cast<float>(height));
            }
        }
        return pts;
    };
    Timing::Change now{0, timing.on, timing.automatic};
    std::size_t next = 0;  // the next change
    std::vector<glm::vec2> at_key;
    int key = 0;
    for (int i = 0; i < shot.frames; ++i) {
        bool starts = i == 0;
        if (next < timing.changes.size() && timing.changes[next].from == i) {
            now = timing.changes[next++];
            starts = true;
        }
        bool is_key = starts;
        if (!is_key && !now.automatic) is_key = (i - now.from) % now.on == 0;
        std::vector<glm::vec2> pts;
        if (now.automatic) {
            pts = screen(i);
            if (!is_key) {
                float slip = 0.0f;
                for (std::size_t k = 0; k < pts.size() && k < at_key.size(); ++k)
                    slip = std::max(slip, glm::length(pts[k] - at_key[k]));
                is_key = slip > timing.slip_px || i - key >= timing.max_hold;
            }
        }
        if (is_key) {
            keys[static_cast<std::size_t>(i)] = true;
            key = i;
            at_key = std::move(pts);
        }
    }
    return keys;
}

SequenceRenderer::SequenceRenderer(const mesh::TriangleMesh& mesh, const scene::Style& style,
                                   std::uint64_t seed, int width, int height, scene::Shot shot,
                                   Timing timing)
    : mesh_(mesh),
      renderer_(mesh, style, seed, width, height),
      style_(style),
      shot_(std::move(shot)),
      seed_(seed),
      timing_(timing),
      keys_(key_frames(shot_, mesh, timing, width, height)) {}

int SequenceRenderer::key_of(int i) const {
    while (i > 0 && !keys_[static_cast<std::size_t>(i)]) --i;
    return i;
}

SequenceRenderer::~SequenceRenderer() = default;

int frames_before(int next, int first, const std::string& state) {
    if (next > first)
        throw InputError(state, 0,
                         fmt::format("this state continues at frame {}, after the first frame "
                                     "asked for, {}",
                                     next, first));
    return first - next;
}

int SequenceRenderer::start_at(int first, const std::string& state) {
    if (!state.empty()) load_state(state);
    return frames_before(next_frame(), first, state);
}

void SequenceRenderer::check_drawable(int frame) const {
    const int margin = renderer_.exact_replay_frames();
    if (inexact_at_ >= 0 && frame < inexact_at_ + margin)
        throw InputError(fmt::format(
            "the state was saved at frame {} for a replay to continue from (without the last {} "
            "frames' looks): draw from frame {} on, or save it with its exact tail",
            inexact_at_, margin, inexact_at_ + margin));
}

double SequenceRenderer::replay_to(int frame, Progress* progress, bool exact_tail) {
    const auto t0 = std::chrono::steady_clock::now();
    if (frame < next_frame())
        throw InputError(
            fmt::format("the state is at frame {}, after frame {}: a sequence only goes forward",
                        next_frame(), frame));
    if (frame > shot_.frames)
        throw InputError(fmt::format("frame {} is past the shot's {} frames", frame, shot_.frames));
    if (exact_tail) check_drawable(frame);  // before the replay's work, not after it
    // On twos: a held frame shows what its key frame laid, so the key frame is drawn (its
    // marks kept, the picture dropped) rather than replayed.
    const int held_from =
        frame < shot_.frames && !keys_[static_cast<std::size_t>(frame)] ? key_of(frame) : -1;
    if (held_from >= 0 && held_from < next_frame())
        throw InputError(fmt::format(
            "frame {} holds the marks of key frame {} (--on {}), which this state is past: "
            "start at a key frame",
            frame, held_from, timing_.describe()));
    const int margin = renderer_.exact_replay_frames();
    const int drawn = held_from >= 0 ? held_from : frame;
    const int exact_from = exact_tail ? drawn - margin : frame;
    if (!exact_tail && margin > 0 && next_frame() < frame) inexact_at_ = frame;
    while (next_frame() < frame) {
        const int i = next_frame();
        deform(i);
        if (i == held_from) {
            // With its passes: the held frames after it may be asked for theirs.
            FramePasses passes;
            renderer_.frame(shot_.camera(i), shot_.models(i), shot_.lights(style_, i), &passes,
                            true);
        } else
            renderer_.replay(shot_.camera(i), shot_.models(i), shot_.lights(style_, i),
                             i >= exact_from, keys_[static_cast<std::size_t>(i)]);
        if (progress) progress->advance();
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

image::Image SequenceRenderer::render_next(FramePasses* passes) {
    const int i = next_frame();
    if (i >= shot_.frames)
        throw InputError(fmt::format("frame {} is past the shot's {} frames", i, shot_.frames));
    check_drawable(i);
    deform(i);
    return renderer_.frame(shot_.camera(i), shot_.models(i), shot_.lights(style_, i), passes,
                           keys_[static_cast<std::size_t>(i)]);
}

void SequenceRenderer::deform(int i) {
    if (const auto pose = shot_.deformed(i))
        renderer_.set_vertices(pose->local, pose->local_normals);
}

nlohmann::json SequenceRenderer::header() const {
    return {{"depict", DEPICT_VERSION},
            {"renderer", style_.shading},
            // Hashed here, when a state is saved or loaded, not for every render.
            {"mesh", hex(mesh_fingerprint(mesh_))},
            {"style", hex(style_fingerprint(style_))},
            {"shot", hex(shot_.fingerprint())},
            {"seed", std::to_string(seed_)},
            {"size", {renderer_.width(), renderer_.height()}},
            {"frames", shot_.frames},
            {"next_frame", next_frame()},
            {"on", timing_.describe()},
            {"inexact_at", inexact_at_}};
}

void SequenceRenderer::save_state(const std::string& path) const {
    write_file_atomic(path, state_bytes(path));
}

std::string SequenceRenderer::state_bytes(const std::string& path) const {
    const int next = next_frame();
    if (next < shot_.frames && !keys_[static_cast<std::size_t>(next)])
        throw InputError(path, 0,
                         fmt::format("frame {} holds the marks of key frame {} (--on {}): a "
                                     "state is saved before a key frame",
                                     next, key_of(next), timing_.describe()));
    ByteWriter body;
    renderer_.save_state(body);
    const std::string head = header().dump();
    std::string bytes(kMagic);
    ByteWriter rest;
    rest.put(kFormat);
    rest.put(std::string_view(head));
    bytes += rest.bytes();
    bytes += body.bytes();
    append_checksum(bytes);
    return bytes;
}

void SequenceRenderer::load_state(const std::string& path) {
    load_state_bytes(read_file(path), path);
}

void SequenceRenderer::load_state_bytes(const std::string& bytes, const std::string& path) {
    if (bytes.size() < kMagic.size() + 8 || bytes.compare(0, kMagic.size(), kMagic) != 0)
        throw InputError(path, 0, "not a depict render state (saved by --save-state)");
    if (!checksum_matches(bytes))
        throw InputError(path, 0, "a damaged render state (its checksum differs)");
    ByteReader in(std::string_view(bytes).substr(kMagic.size(), bytes.size() - kMagic.size() - 8),
                  path);
    if (in.get<std::uint32_t>() != kFormat)
        throw InputError(path, 0, "a render state of another format (made by another depict)");
    nlohmann::json head;
    try {
        head = nlohmann::json::parse(in.get_string());
    } catch (const nlohmann::json::exception&) {
        throw InputError(path, 0, "a render state whose header is not JSON");
    }
    const nlohmann::json want = header();
    // The first difference, said as a user would fix it.
    const std::pair<const char*, const char*> checks[] = {
        {"depict", "another version of depict"},
        {"renderer", "another renderer"},
        {"mesh", "another mesh"},
        {"style", "another style"},
        {"seed", "another --seed"},
        {"size", "another --size"},
        {"frames", "another --frames"},
        {"on", "another --on"},
        {"shot", "another camera path, object motion or light orbit"}};
    for (const auto& [key, what] : checks) {
        if (!head.contains(key) || head[key] != want[key])
            throw InputError(
                path, 0,
                fmt::format("this render state was saved for {} ({}: {}, here {})", what, key,
                            head.value(key, nlohmann::json()).dump(), want[key].dump()));
    }
    const nlohmann::json next = head.value("next_frame", nlohmann::json());
    if (!next.is_number_integer() || next.get<int>() < 1 || next.get<int>() > shot_.frames)
        throw InputError(path, 0, "a render state without a valid next frame");
    const nlohmann::json inexact = head.value("inexact_at", nlohmann::json(-1));
    if (!inexact.is_number_integer() || inexact.get<int>() > next.get<int>())
        throw InputError(path, 0, "a render state with a damaged header (inexact_at)");
    renderer_.load_state(in, shot_.camera(0), shot_.models(0));
    inexact_at_ = inexact.get<int>();
    if (!in.done()) in.fail("bytes after the render state");
    if (next_frame() != next.get<int>())
        in.fail("a render state whose frame count differs from its header");
}

}  // namespace depict::render
