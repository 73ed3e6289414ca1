// Stop-motion timing (render/sequence.h Timing, thesis ch. 5.2): on N the marks — painterly
// strokes, pattern frames, lines — are re-laid every N frames and held between while the
// shading under them follows the motion; on 1 is every frame as before; on auto holds longer
// when the motion is slow; shards starting on a held frame are the frames of one run.
#include <gtest/gtest.h>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/mesh/procedural.h"
#include "depict/render/sequence.h"
#include "helpers.h"

namespace depict::render {
namespace {

constexpr int kW = 160, kH = 120, kFrames = 8;

scene::Shot shot_of(const mesh::TriangleMesh& m, const std::string& path, int frames = kFrames) {
    return test::shot_along(m, path, frames, kW, kH);
}

bool same_frames(const std::vector<PatternFrame>& a, const std::vector<PatternFrame>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].o != b[i].o || a[i].u != b[i].u || a[i].v != b[i].v) return false;
    return true;
}

TEST(Timing, ParseAndKeys) {
    EXPECT_EQ(Timing::parse("2").on, 2);
    EXPECT_TRUE(Timing::parse("auto").automatic);
    for (const char* bad : {"0", "9", "", "two", "-1", "2x"})
        EXPECT_THROW(Timing::parse(bad), InputError) << bad;
    const mesh::TriangleMesh m = mesh::builtin_mesh("torus");
    const std::vector<bool> on3 = key_frames(shot_of(m, "orbit:90"), m, Timing::parse("3"), kW, kH);
    EXPECT_EQ(on3, (std::vector<bool>{true, false, false, true, false, false, true, false}));
    // Auto: a slow orbit is held longer than a fast one; never longer than 4 frames.
    auto keys = [&](const char* path) {
        const std::vector<bool> k =
            key_frames(shot_of(m, path, 24), m, Timing::parse("auto"), kW, kH);
        int n = 0, hold = 0, longest = 0;
        for (bool b : k) {
            n += b ? 1 : 0;
            hold = b ? 1 : hold + 1;
            longest = std::max(longest, hold);
        }
        EXPECT_TRUE(k[0]) << path;
        EXPECT_LE(longest, 4) << path;
        return n;
    };
    // A list for the shots of a sequence: each shot's first frame a key frame.
    const scene::Shot ten = shot_of(m, "orbit:90", 10);
    auto list = [&](const char* spec) {
        std::vector<int> out;
        const std::vector<bool> k = key_frames(ten, m, Timing::parse(spec), kW, kH);
        for (std::size_t i = 0; i < k.size(); ++i)
            if (k[i]) out.push_back(static_cast<int>(i));
        return out;
    };
    EXPECT_EQ(list("2,1@5"), (std::vector<int>{0, 2, 4, 5, 6, 7, 8, 9}));
    EXPECT_EQ(list("3,2@4"), (std::vector<int>{0, 3, 4, 6, 8}));
    EXPECT_EQ(list("4,auto@5,4@8").front(), 0);
    EXPECT_EQ(Timing::parse("2,1@5,auto@7").describe(), "2,1@5,auto@7");
    for (const char* bad : {"2,1", "2,1@0", "2,1@5,3@4", "2,9@3", "2,1@x", "2,"})
        EXPECT_THROW(Timing::parse(bad), InputError) << bad;
    EXPECT_THROW(key_frames(ten, m, Timing::parse("2,1@10"), kW, kH), InputError);
    const int slow = keys("orbit:5"), fast = keys("orbit:120");
    EXPECT_EQ(slow, 6);   // 24 frames held 4 each: the slip stays under 3 pixels
    EXPECT_EQ(fast, 24);  // every frame: the surface slips more than 3 pixels a frame
}

// On 1 is the renderer drawing each frame in turn (the output before timing existed).
TEST(Timing, OnOneIsEveryFrame) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::builtin_mesh("torus");
    for (const char* style : {"painterly", "hatching"}) {
        const scene::Style st = scene::load_style(style);
        const scene::Shot shot = shot_of(m, "orbit:60");
        SequenceRenderer seq(m, st, 5, kW, kH, shot, Timing::parse("1"));
        StyleRenderer plain(m, st, 5, kW, kH);
        for (int i = 0; i < kFrames; ++i)
            ASSERT_TRUE(seq.render_next().pixels() ==
                        plain.frame(shot.camera(i), shot.models(i), shot.lights(st, i)).pixels())
                << style << " frame " << i;
    }
}

TEST(Timing, OnTwosHoldsTheMarksWhileTheShadingMoves) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::builtin_mesh("torus");
    const scene::Shot shot = shot_of(m, "orbit:60");
    // Painterly: a held frame is its key frame's strokes.
    {
        const scene::Style st = scene::load_style("painterly");
        SequenceRenderer seq(m, st, 5, kW, kH, shot, Timing::parse("2"));
        std::vector<image::Image> f;
        for (int i = 0; i < kFrames; ++i) f.push_back(seq.render_next());
        for (int k = 0; k < kFrames / 2; ++k)
            EXPECT_TRUE(f[2 * k].pixels() == f[2 * k + 1].pixels()) << k;
        EXPECT_TRUE(f[1].pixels() != f[2].pixels());
    }
    // Hatching with lines: the pattern frames and the lines are held, the tone follows.
    {
        const scene::Style st = scene::parse_style(
            R"({"shading": "hatching", "lines": {"kinds": "silhouette", "width": 2}})", "h.json");
        SequenceRenderer seq(m, st, 5, kW, kH, shot, Timing::parse("2"));
        std::vector<FramePasses> p(kFrames);
        std::vector<std::vector<PatternFrame>> frames;
        for (int i = 0; i < kFrames; ++i) {
            seq.render_next(&p[i]);
            frames.push_back(seq.renderer().pattern_frames());
            EXPECT_EQ(seq.stats().held, i % 2 == 1) << i;
        }
        for (int k = 0; k < kFrames / 2; ++k) {
            EXPECT_TRUE(same_frames(frames[2 * k], frames[2 * k + 1])) << k;
            EXPECT_TRUE(p[2 * k].find("lines_silhouette")->image.pixels() ==
                        p[2 * k + 1].find("lines_silhouette")->image.pixels())
                << k;
            EXPECT_TRUE(p[2 * k].find("normal")->image.pixels() !=
                        p[2 * k + 1].find("normal")->image.pixels())
                << k << ": the surface under the marks moved";
        }
        EXPECT_FALSE(same_frames(frames[1], frames[2]));
        EXPECT_TRUE(p[1].find("lines_silhouette")->image.pixels() !=
                    p[2].find("lines_silhouette")->image.pixels());
    }
}

// Shards on twos: a shard starting on a held frame draws its key frame first.
TEST(Timing, ShardsOnTwosAreTheFramesOfOneRun) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::builtin_mesh("torus");
    const scene::Shot shot = shot_of(m, "orbit:60+dolly:0.7");
    for (const char* style : {"painterly", "halftone"}) {
        const scene::Style st = scene::load_style(style);
        std::vector<image::Image> whole;
        {
            SequenceRenderer seq(m, st, 5, kW, kH, shot, Timing::parse("3"));
            for (int i = 0; i < kFrames; ++i) whole.push_back(seq.render_next());
        }
        for (int first : {1, 4, 5}) {
            SequenceRenderer seq(m, st, 5, kW, kH, shot, Timing::parse("3"));
            seq.replay_to(first);
            for (int i = first; i < kFrames; ++i)
                ASSERT_TRUE(seq.render_next().pixels() == whole[i].pixels())
                    << style << ": frame " << i << " of the shard from " << first;
        }
        // The same with passes: a held frame's strokes come from its key frame, drawn first.
        {
            SequenceRenderer seq(m, st, 5, kW, kH, shot, Timing::parse("3"));
            seq.replay_to(4);
            FramePasses p;
            ASSERT_TRUE(seq.render_next(&p).pixels() == whole[4].pixels()) << style;
            EXPECT_FALSE(p.passes.empty());
        }
        // A state is saved before a key frame only.
        test::TempDir dir;
        SequenceRenderer seq(m, st, 5, kW, kH, shot, Timing::parse("3"));
        seq.replay_to(2);
        EXPECT_THROW(seq.save_state((dir / "s.state").string()), InputError);
        seq.replay_to(3);
        seq.save_state((dir / "s.state").string());
        SequenceRenderer other(m, st, 5, kW, kH, shot, Timing::parse("2"));
        EXPECT_THROW(other.load_state((dir / "s.state").string()), InputError) << "--on differs";
    }
}

}  // namespace
}  // namespace depict::render
