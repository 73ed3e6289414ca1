#include "depict/core/file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>

#include "depict/core/error.h"

namespace depict {
namespace fs = std::filesystem;

namespace {
std::mutex g_inputs_mutex;
std::vector<fs::path> g_inputs;
}  // namespace

std::string read_file(const fs::path& path, std::uintmax_t max_bytes) {
    std::error_code ec;
    auto status = fs::status(path, ec);
    if (ec || !fs::exists(status)) throw InputError(path.string(), 0, "no such file");
    if (fs::is_directory(status)) throw InputError(path.string(), 0, "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path.string() + ": cannot open for reading: " + std::strerror(errno));
    auto size = fs::file_size(path, ec);
    if (!ec && size > max_bytes)
        throw InputError(path.string(), 0,
                         "file is " + std::to_string(size) + " bytes, over the limit of " +
                             std::to_string(max_bytes));
    protect_input(path);
    std::string data;
    if (!ec) data.reserve(static_cast<std::size_t>(size));
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw IoError(path.string() + ": read failed");
    return data;
}

void protect_input(const fs::path& path) {
    std::lock_guard lock(g_inputs_mutex);
    g_inputs.push_back(path);
}

void release_input(const fs::path& path) {
    std::lock_guard lock(g_inputs_mutex);
    std::error_code ec;
    const fs::path target = fs::weakly_canonical(path, ec);
    g_inputs.erase(std::remove_if(g_inputs.begin(), g_inputs.end(),
                                  [&](const fs::path& in) {
                                      std::error_code e2;
                                      return fs::weakly_canonical(in, e2) == target;
                                  }),
                   g_inputs.end());
}

void clear_protected_inputs() {
    std::lock_guard lock(g_inputs_mutex);
    g_inputs.clear();
}

InputsScope::InputsScope() {
    std::lock_guard lock(g_inputs_mutex);
    mark_ = g_inputs.size();
}

InputsScope::~InputsScope() {
    std::lock_guard lock(g_inputs_mutex);
    if (g_inputs.size() > mark_) g_inputs.resize(mark_);
}

void check_not_input(const fs::path& target) {
    std::lock_guard lock(g_inputs_mutex);
    for (const auto& in : g_inputs) {
        std::error_code ec;
        bool same = fs::exists(target, ec) && fs::equivalent(in, target, ec) && !ec;
        if (same || fs::weakly_canonical(in, ec) == fs::weakly_canonical(target, ec))
            throw InputError(target.string(), 0, "refusing to overwrite an input of this command");
    }
}

void write_file_atomic(const fs::path& target, std::string_view data) {
    check_not_input(target);
    fs::path dir = target.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(target.string(), 0, "output folder " + dir.string() + " does not exist");
    if (fs::is_directory(target, ec))
        throw InputError(target.string(), 0, "output path is a directory");

    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    int fd = mkstemp(tmpl.data());
    if (fd < 0)
        throw IoError(target.string() + ": cannot create a temporary file in " + dir.string() +
                      ": " + std::strerror(errno));
    const char* p = data.data();
    std::size_t left = data.size();
    bool ok = true;
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            ok = false;
            break;
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    int saved = errno;
    if (ok && ::fsync(fd) != 0) ok = false, saved = errno;
    // mkstemp creates 0600; give the output the usual permissions (subject to umask).
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    if (::close(fd) != 0 && ok) ok = false, saved = errno;
    if (!ok || std::rename(tmpl.c_str(), target.c_str()) != 0) {
        if (ok) saved = errno;
        ::unlink(tmpl.c_str());
        throw IoError(target.string() + ": write failed: " + std::strerror(saved));
    }
}

}  // namespace depict
