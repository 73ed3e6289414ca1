// Sequences rendered in shards (render/sequence.h): frames A..B of a shot are the same pixels as
// the same frames of one run from frame 0, for every renderer whose frames carry state —
// painterly aging, the pattern frames through a level-of-detail fold, the X-Toon motion map —
// whether the state is replayed from frame 0 or loaded from a checkpoint; checkpoints made from
// anything else are refused; and without the replay the frames differ (the test can fail).
#include "depict/render/sequence.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <ostream>

#include "depict/core/binary.h"
#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/procedural.h"
#include "helpers.h"

namespace depict::render {
namespace {
namespace fs = std::filesystem;

constexpr int kW = 160, kH = 120, kFrames = 18;

scene::Shot shot_of(const mesh::TriangleMesh& m, const std::string& path,
                    const std::string& motion = "") {
    return test::shot_along(m, path, kFrames, kW, kH, motion);
}

std::vector<image::Image> one_run(const mesh::TriangleMesh& m, const scene::Style& st,
                                  const scene::Shot& shot) {
    SequenceRenderer seq(m, st, 7, kW, kH, shot);
    std::vector<image::Image> out;
    for (int i = 0; i < shot.frames; ++i) out.push_back(seq.render_next());
    return out;
}

// A checkpoint of `shot` (seed 7) at `frame`, replayed from frame 0.
void save_state_at(const mesh::TriangleMesh& m, const scene::Style& st, const scene::Shot& shot,
                   int frame, const std::string& path, bool exact_tail = true) {
    SequenceRenderer seq(m, st, 7, kW, kH, shot);
    seq.replay_to(frame, nullptr, exact_tail);
    seq.save_state(path);
}

struct Case {
    const char* style;
    const char* mesh;
    const char* path;
    const char* motion;
};

// In test names and failures: the style (not the bytes of the struct).
void PrintTo(const Case& c, std::ostream* os) { *os << c.style << " on " << c.mesh; }

class ShardedSequence : public ::testing::TestWithParam<Case> {};

TEST_P(ShardedSequence, ThreeShardsGiveTheBytesOfOneRun) {
    gl::headless_context();
    const Case c = GetParam();
    const mesh::TriangleMesh m = mesh::builtin_mesh(c.mesh);
    const scene::Style st = scene::load_style(c.style);
    const scene::Shot shot = shot_of(m, c.path, c.motion);
    const std::vector<image::Image> whole = one_run(m, st, shot);
    // Three shards, each in a renderer of its own as on another machine: the state before the
    // shard is replayed from frame 0.
    const int cuts[][2] = {{0, 5}, {6, 11}, {12, 17}};
    for (const auto& cut : cuts) {
        SequenceRenderer seq(m, st, 7, kW, kH, shot);
        seq.replay_to(cut[0]);
        for (int i = cut[0]; i <= cut[1]; ++i)
            ASSERT_EQ(seq.render_next().pixels(), whole[i].pixels())
                << c.style << ": frame " << i << " of the shard " << cut[0] << ":" << cut[1];
    }
    // Through checkpoints: shard k loads what shard k − 1 saved.
    test::TempDir dir;
    for (int k = 0; k < 3; ++k) {
        SequenceRenderer seq(m, st, 7, kW, kH, shot);
        if (k > 0) seq.load_state((dir / fmt::format("s{}.state", k - 1)).string());
        ASSERT_EQ(seq.next_frame(), cuts[k][0]);
        for (int i = cuts[k][0]; i <= cuts[k][1]; ++i)
            ASSERT_EQ(seq.render_next().pixels(), whole[i].pixels())
                << c.style << ": frame " << i << " after a checkpoint";
        seq.save_state((dir / fmt::format("s{}.state", k)).string());
    }
    // The state matters: the frame drawn as a first frame (no replay) is another picture.
    if (std::string(c.style) != "toon") {
        StyleRenderer plain(m, st, 7, kW, kH);
        const image::Image cold =
            plain.frame(shot.camera(12), shot.models(12), shot.lights(st, 12));
        EXPECT_NE(cold.pixels(), whole[12].pixels()) << c.style << ": frame 12 needs no state?";
    }
}

// painterly: strokes age in and out as the orbit and dolly change the cut; halftone: a dolly to
// 0.4 of the distance scales the pattern 2.5×, through the level-of-detail fold at s0 = 1.3;
// xtoon-motion: the motion map of objects spinning at different speeds; toon: no state at all.
INSTANTIATE_TEST_SUITE_P(
    Renderers, ShardedSequence,
    ::testing::Values(Case{"painterly", "torus", "orbit:120+dolly:0.6", ""},
                      Case{"halftone", "torus", "orbit:40+dolly:0.4", ""},
                      Case{"hatching", "pair", "dolly:0.5", "0:spin:90+1:move:0.3,0,0"},
                      Case{"xtoon-motion", "pair", "orbit:30", "0:spin:180+1:spin:30,x"},
                      Case{"toon", "sphere", "orbit:90", ""}),
    [](const ::testing::TestParamInfo<Case>& p) {
        std::string n = p.param.style;
        for (auto& ch : n)
            if (ch == '-') ch = '_';
        return n;
    });

TEST(SequenceState, ACheckpointFromAnythingElseIsRefused) {
    gl::headless_context();
    test::TempDir dir;
    const mesh::TriangleMesh torus = mesh::builtin_mesh("torus");
    const scene::Style paint = scene::load_style("painterly");
    const scene::Shot shot = shot_of(torus, "orbit:90");
    const std::string state = (dir / "a.state").string();
    save_state_at(torus, paint, shot, 4, state);
    auto refused = [&](SequenceRenderer& seq, const std::string& path, const std::string& why) {
        try {
            seq.load_state(path);
            ADD_FAILURE() << "loaded a state: expected " << why;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
        }
    };
    SequenceRenderer other_style(torus, scene::load_style("painterly-layers"), 7, kW, kH, shot);
    refused(other_style, state, "another style");
    const mesh::TriangleMesh sphere = mesh::builtin_mesh("sphere");
    SequenceRenderer other_mesh(sphere, paint, 7, kW, kH, shot_of(sphere, "orbit:90"));
    refused(other_mesh, state, "another mesh");
    SequenceRenderer other_seed(torus, paint, 8, kW, kH, shot);
    refused(other_seed, state, "another --seed");
    SequenceRenderer other_size(torus, paint, 7, kW, kH + 2, shot);
    refused(other_size, state, "another --size");
    SequenceRenderer other_shot(torus, paint, 7, kW, kH, shot_of(torus, "orbit:91"));
    refused(other_shot, state, "another camera path");
    SequenceRenderer other_renderer(torus, scene::load_style("halftone"), 7, kW, kH, shot);
    refused(other_renderer, state, "another renderer");
    // Damaged: every byte flipped in turn at a few places, and truncations.
    const std::string bytes = test::read_text(state);
    SequenceRenderer same(torus, paint, 7, kW, kH, shot);
    for (std::size_t at : {std::size_t{0}, std::size_t{20}, bytes.size() / 2, bytes.size() - 1}) {
        std::string bad = bytes;
        bad[at] = static_cast<char>(bad[at] ^ 0x5a);
        test::write_text(dir / "bad.state", bad);
        EXPECT_THROW(same.load_state((dir / "bad.state").string()), InputError) << at;
        test::write_text(dir / "short.state", bytes.substr(0, at));
        EXPECT_THROW(same.load_state((dir / "short.state").string()), InputError) << at;
    }
    // Another version of depict: the header says so (its checksum made anew, as a real file of
    // that version would have it).
    {
        std::string other = bytes;
        const std::string mine = std::string("\"depict\":\"") + DEPICT_VERSION + "\"";
        const std::size_t at = other.find(mine);
        ASSERT_NE(at, std::string::npos);
        other.replace(at + 10, std::string(DEPICT_VERSION).size(),
                      std::string(std::string(DEPICT_VERSION).size(), '9'));
        Fnv1a h;
        h.add(other.data(), other.size() - 8);
        const std::uint64_t sum = h.value();
        std::memcpy(other.data() + other.size() - 8, &sum, 8);
        test::write_text(dir / "version.state", other);
        refused(same, (dir / "version.state").string(), "another version of depict");
    }
    test::write_text(dir / "text.state", "depict-state\nnot really");
    refused(same, (dir / "text.state").string(), "text.state");
    same.load_state(state);  // the right one still loads
    EXPECT_EQ(same.next_frame(), 4);
    EXPECT_THROW(same.replay_to(2), InputError);  // a sequence only goes forward
}

TEST(SequenceState, AReplayStateIsDrawnFromAfterItsExactTail) {
    // A state saved without its exact tail (what depict.dask's checkpoint chain saves): drawing
    // at once is refused; replaying the exact tail first gives the frames of one run.
    gl::headless_context();
    test::TempDir dir;
    const mesh::TriangleMesh torus = mesh::builtin_mesh("torus");
    const scene::Style paint = scene::load_style("painterly");
    const scene::Shot shot = shot_of(torus, "orbit:120+dolly:0.6");
    const int margin = exact_replay_frames(paint);
    ASSERT_EQ(margin, 10);  // the preset's aging_frames (8) + 2
    EXPECT_EQ(exact_replay_frames(scene::load_style("halftone")), 0);
    const std::vector<image::Image> whole = one_run(torus, paint, shot);
    const std::string state = (dir / "r.state").string();
    save_state_at(torus, paint, shot, 4, state, /*exact_tail=*/false);
    SequenceRenderer too_soon(torus, paint, 7, kW, kH, shot);
    too_soon.load_state(state);
    EXPECT_THROW(too_soon.render_next(), InputError);
    EXPECT_THROW(too_soon.replay_to(4 + margin - 1), InputError);
    SequenceRenderer later(torus, paint, 7, kW, kH, shot);
    later.load_state(state);
    later.replay_to(4 + margin);
    for (int i = 4 + margin; i < kFrames; ++i)
        ASSERT_EQ(later.render_next().pixels(), whole[i].pixels()) << "frame " << i;
}

TEST(FrameRange, ParsesInclusiveRangesWithinTheFrames) {
    EXPECT_EQ(FrameRange::parse("3:7", 10).first, 3);
    EXPECT_EQ(FrameRange::parse("3:7", 10).last, 7);
    EXPECT_EQ(FrameRange::parse("3:", 10).last, 9);
    EXPECT_EQ(FrameRange::parse(":4", 10).first, 0);
    EXPECT_EQ(FrameRange::parse("5", 10).count(), 1);
    EXPECT_EQ(FrameRange::parse(":", 10).count(), 10);
    for (const char* bad : {"7:3", "3:10", "-1:2", "a:b", "1:2:3", "", "1.5:2", " 1:2"})
        EXPECT_THROW(FrameRange::parse(bad, 10), InputError) << bad;
}

}  // namespace
}  // namespace depict::render
