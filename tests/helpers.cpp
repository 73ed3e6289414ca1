#include "helpers.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glm/common.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "depict/color/spaces.h"
#include "depict/scene/camera.h"

namespace depict::test {
namespace fs = std::filesystem;

bool in_ci() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

fs::path test_data_dir() {
    if (const char* e = std::getenv("DEPICT_TEST_DATA")) return e;
    if (const char* h = std::getenv("HOME")) return fs::path(h) / ".cache/depict/test-data";
    return "/nonexistent";
}

fs::path data_file(const std::string& rel) {
    for (fs::path p : {test_data_dir() / rel, test_data_dir() / "deb" / rel, fs::path("/") / rel})
        if (fs::exists(p)) return p;
    return {};
}

fs::path sketches_dir() {
    auto has_sketch = [](const fs::path& dir) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) return false;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.path().extension() == ".scap") return true;
        return false;
    };
    if (const char* e = std::getenv("DEPICT_SKETCHES"); e && *e)
        return has_sketch(e) ? fs::path(e) : fs::path();
    const fs::path beside = fs::path(DEPICT_SOURCE_DIR) / "../shared/data/sketches";
    return has_sketch(beside) ? beside.lexically_normal() : fs::path();
}

TempDir::TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "depict-test-XXXXXX").string();
    if (!mkdtemp(tmpl.data()))
        throw std::runtime_error("TempDir: mkdtemp failed for " + tmpl + ": " +
                                 std::strerror(errno));
    path_ = tmpl;
}
TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

int count_files(const std::filesystem::path& dir) {
    int n = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        n += e.is_regular_file();
    return n;
}

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::uint32_t crc32(const std::string& data) {
    static std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : data) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}
namespace {
void put32(std::string& s, std::uint32_t v) {
    for (int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
}
void chunk(std::string& png, const char* type, const std::string& data) {
    put32(png, static_cast<std::uint32_t>(data.size()));
    std::string td = std::string(type, 4) + data;
    png += td;
    put32(png, crc32(td));
}
}  // namespace

std::string encode_png_raw(int width, int height, int channels, int bits,
                           const std::vector<std::uint16_t>& samples) {
    static const int color_type[] = {0, 0, 4, 2, 6};
    std::string raw;
    std::size_t i = 0;
    for (int y = 0; y < height; ++y) {
        raw += '\0';  // filter: none
        for (int x = 0; x < width * channels; ++x, ++i) {
            if (bits == 16) raw += static_cast<char>(samples[i] >> 8);
            raw += static_cast<char>(samples[i] & 0xFF);
        }
    }
    // zlib stream of stored blocks, Adler-32 at the end.
    std::string z = "\x78\x01";
    for (std::size_t pos = 0; pos < raw.size() || pos == 0;) {
        std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
        bool last = pos + n >= raw.size();
        z += static_cast<char>(last ? 1 : 0);
        z += static_cast<char>(n & 0xFF);
        z += static_cast<char>(n >> 8);
        z += static_cast<char>(~n & 0xFF);
        z += static_cast<char>((~n >> 8) & 0xFF);
        z += raw.substr(pos, n);
        pos += n;
        if (last) break;
    }
    std::uint32_t a = 1, b = 0;
    for (unsigned char c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    put32(z, (b << 16) | a);
    std::string png = "\x89PNG\r\n\x1a\n";
    std::string ihdr;
    put32(ihdr, static_cast<std::uint32_t>(width));
    put32(ihdr, static_cast<std::uint32_t>(height));
    ihdr += static_cast<char>(bits);
    ihdr += static_cast<char>(color_type[channels]);
    ihdr += std::string("\0\0\0", 3);
    chunk(png, "IHDR", ihdr);
    chunk(png, "IDAT", z);
    chunk(png, "IEND", "");
    return png;
}

CliResult run_cli(const std::vector<std::string>& args) {
    CliResult r;
    char out_tmpl[] = "/tmp/depict-cli-out-XXXXXX";
    char err_tmpl[] = "/tmp/depict-cli-err-XXXXXX";
    int out_fd = mkstemp(out_tmpl), err_fd = mkstemp(err_tmpl);
    pid_t pid = fork();
    if (pid == 0) {
        dup2(out_fd, 1);
        dup2(err_fd, 2);
        int devnull = open("/dev/null", O_RDONLY);
        dup2(devnull, 0);
        std::vector<char*> argv;
        std::string bin = DEPICT_CLI_PATH;
        argv.push_back(bin.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(bin.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    close(out_fd);
    close(err_fd);
    r.out = read_text(out_tmpl);
    r.err = read_text(err_tmpl);
    unlink(out_tmpl);
    unlink(err_tmpl);
    return r;
}

double fraction_different(const image::Image& a, const image::Image& b, float tol) {
    if (a.width() != b.width() || a.height() != b.height()) return 1.0;
    std::size_t bad = 0;
    for (std::size_t i = 0; i < a.pixel_count(); ++i) {
        glm::vec4 d = glm::abs(a.data()[i] - b.data()[i]);
        if (std::max(std::max(d.r, d.g), std::max(d.b, d.a)) > tol) ++bad;
    }
    return static_cast<double>(bad) / static_cast<double>(a.pixel_count());
}

std::string capture(const std::string& command, int* code) {
    std::string out;
    FILE* f = popen(command.c_str(), "r");
    if (!f) {
        if (code) *code = -1;
        return out;
    }
    char buf[4096];
    std::size_t n = 0;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
    const int status = pclose(f);
    if (code) *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

scene::Shot shot_along(const mesh::TriangleMesh& m, const std::string& path, int frames, int width,
                       int height, const std::string& motion) {
    scene::Shot s;
    s.frames = frames;
    s.path = scene::CameraPath::parse(path);
    s.base = scene::frame_model(m, static_cast<float>(width) / static_cast<float>(height),
                                glm::vec3(-0.35f, -0.35f, -1.0f), 35.0f);
    s.radius = m.bounding_radius();
    s.motion = scene::ObjectMotion::parse(motion, m.object_count());
    for (const auto& b : mesh::object_bounds(m)) s.centres.push_back(b.center());
    return s;
}

bool have_program(const std::string& name) {
    return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

std::string hatch_svg(int n, bool one_element) {
    std::string s =
        "<svg xmlns='http://www.w3.org/2000/svg' width='200' height='200' viewBox='0 0 200 200'>";
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double cx = 10 + x * 16 + (y % 2) * 8, cy = 10 + y * 14;
            s += "<path d='M" + std::to_string(cx - 4) + "," + std::to_string(cy - 3) + " L" +
                 std::to_string(cx + 4) + "," + std::to_string(cy + 3) +
                 "' stroke='black' fill='none'/>";
            if (one_element) return s + "</svg>";
        }
    return s + "</svg>";
}

image::Image bands_image(const std::vector<std::string>& colors, int w, int h) {
    image::Image img(w * static_cast<int>(colors.size()), h);
    for (int x = 0; x < img.width(); ++x) {
        const glm::dvec3 lin =
            color::srgb_to_linear(color::parse_hex(colors[static_cast<std::size_t>(x / w)]));
        for (int y = 0; y < h; ++y) img.at(x, y) = glm::vec4(glm::vec3(lin), 1.0f);
    }
    return img;
}

}  // namespace depict::test
