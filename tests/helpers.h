#pragma once
// Shared fixtures and factories for the depict tests.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "depict/image/image.h"
#include "depict/mesh/mesh.h"
#include "depict/scene/shot.h"

namespace depict::test {

//! The test-data cache filled by scripts/test-data.sh ($DEPICT_TEST_DATA or
//! ~/.cache/depict/test-data).
std::filesystem::path test_data_dir();

//! A file of the test data: the path under the cache, or under / for files of installed
//! packages (e.g. "usr/share/assimp/models/PLY/Wuson.ply"). Returns "" when missing: tests then
//! GTEST_SKIP, except under CI (CI=true) where missing data is a failure.
std::filesystem::path data_file(const std::string& relative);

#define DEPICT_REQUIRE_DATA(var, rel)                                                   \
    const std::filesystem::path var = ::depict::test::data_file(rel);                   \
    if (var.empty()) {                                                                  \
        if (::depict::test::in_ci()) FAIL() << "test data missing under CI: " << (rel); \
        GTEST_SKIP() << "test data missing (run scripts/test-data.sh): " << (rel);      \
    }

bool in_ci();

//! The folder of real hand-drawn sketches (.scap with the artists' clusters): $DEPICT_SKETCHES,
//! else shared/data/sketches beside the source tree (there beside CI's clone, not beside a
//! user's). Returns "" when neither holds a sketch.
std::filesystem::path sketches_dir();

//! Skip the test (never fail it, CI included) when the real sketches are not there.
#define DEPICT_REQUIRE_SKETCHES(var)                                                       \
    const std::filesystem::path var = ::depict::test::sketches_dir();                      \
    if (var.empty())                                                                       \
        GTEST_SKIP() << "the real sketches are not here: set DEPICT_SKETCHES to a folder " \
                        "of .scap files (CI has them in ../shared/data/sketches)";

//! A fresh empty folder for one test, removed afterwards. Throws when none can be made (it
//! never falls back to a shared folder, which its destructor would then delete).
class TempDir {
  public:
    TempDir();
    ~TempDir();
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  private:
    std::filesystem::path path_;
};

void write_text(const std::filesystem::path& p, const std::string& text);
//! Regular files under `dir`, at any depth (a failed command must not add one).
int count_files(const std::filesystem::path& dir);
std::string read_text(const std::filesystem::path& p);

//! CRC-32 (ISO 3309, as PNG chunks use it), written here independently of zlib.
std::uint32_t crc32(const std::string& data);

//! A minimal PNG encoder written independently of stb (stored deflate blocks), so the reader
//! can be tested on 16-bit and grey files that stb cannot write. `samples` holds
//! width*height*channels values (8 or 16 bit).
std::string encode_png_raw(int width, int height, int channels, int bits,
                           const std::vector<std::uint16_t>& samples);

struct CliResult {
    int code = -1;
    std::string out, err;
};
//! Run the depict binary with `args` (no shell interpretation of the arguments).
CliResult run_cli(const std::vector<std::string>& args);
//! \brief Run a shell command line, its standard output captured (a peer tool: oiiotool,
//! ffprobe). `code` gets its exit status.
std::string capture(const std::string& command, int* code = nullptr);
//! \brief Whether a program is on PATH.
bool have_program(const std::string& name);
//! \brief A shot of `frames` frames along the camera path `path` (scene/camera_path.h), the
//! objects moving by `motion` (scene/object_motion.h), framed for a width×height picture as
//! `depict render` frames it.
scene::Shot shot_along(const mesh::TriangleMesh& m, const std::string& path, int frames, int width,
                       int height, const std::string& motion = "");

//! A hatching sample: n × n short diagonal strokes on a staggered grid (16 apart across,
//! 14 down) in a 200 × 200 SVG; `one_element` stops after the first stroke.
std::string hatch_svg(int n, bool one_element = false);

//! Vertical bands of the given sRGB colours (#rrggbb), `w` pixels wide each, `h` high.
image::Image bands_image(const std::vector<std::string>& colors, int w, int h);

//! Fraction of pixels whose largest channel difference exceeds `tol`.
double fraction_different(const image::Image& a, const image::Image& b, float tol);

}  // namespace depict::test
