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
constexpr std::uint32_t kFormat = 1;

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

SequenceRenderer::SequenceRenderer(const mesh::TriangleMesh& mesh, const scene::Style& style,
                                   std::uint64_t seed, int width, int height, scene::Shot shot)
    : mesh_(mesh),
      renderer_(mesh, style, seed, width, height),
      style_(style),
      shot_(std::move(shot)),
      seed_(seed) {}

SequenceRenderer::~SequenceRenderer() = default;

int SequenceRenderer::start_at(int first, const std::string& state) {
    if (!state.empty()) {
        load_state(state);
        if (next_frame() > first)
            throw InputError(state, 0,
                             fmt::format("this state continues at frame {}, after the first "
                                         "frame asked for, {}",
                                         next_frame(), first));
    }
    return first - next_frame();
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
    const int margin = renderer_.exact_replay_frames();
    const int exact_from = exact_tail ? frame - margin : frame;
    if (!exact_tail && margin > 0 && next_frame() < frame) inexact_at_ = frame;
    while (next_frame() < frame) {
        const int i = next_frame();
        renderer_.replay(shot_.camera(i), shot_.models(i), shot_.lights(style_, i),
                         i >= exact_from);
        if (progress) progress->advance();
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

image::Image SequenceRenderer::render_next() {
    const int i = next_frame();
    if (i >= shot_.frames)
        throw InputError(fmt::format("frame {} is past the shot's {} frames", i, shot_.frames));
    check_drawable(i);
    return renderer_.frame(shot_.camera(i), shot_.models(i), shot_.lights(style_, i));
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
            {"inexact_at", inexact_at_}};
}

void SequenceRenderer::save_state(const std::string& path) const {
    ByteWriter body;
    renderer_.save_state(body);
    const std::string head = header().dump();
    std::string bytes(kMagic);
    ByteWriter rest;
    rest.put(kFormat);
    rest.put(std::string_view(head));
    bytes += rest.bytes();
    bytes += body.bytes();
    Fnv1a h;
    h.add(bytes.data(), bytes.size());
    const std::uint64_t sum = h.value();
    bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
    write_file_atomic(path, bytes);
}

void SequenceRenderer::load_state(const std::string& path) {
    const std::string bytes = read_file(path);
    if (bytes.size() < kMagic.size() + 8 || bytes.compare(0, kMagic.size(), kMagic) != 0)
        throw InputError(path, 0, "not a depict render state (saved by --save-state)");
    std::uint64_t sum = 0;
    std::memcpy(&sum, bytes.data() + bytes.size() - 8, 8);
    Fnv1a h;
    h.add(bytes.data(), bytes.size() - 8);
    if (h.value() != sum)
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
