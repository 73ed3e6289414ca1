#include "watch.h"

#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>

namespace depict::studio {
namespace fs = std::filesystem;

namespace {
std::string canonical_name(const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return (ec ? p : c).string();
}
}  // namespace

FolderWatch::FolderWatch() : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {}

FolderWatch::~FolderWatch() {
    if (fd_ >= 0) close(fd_);
}

void FolderWatch::set_files(const std::vector<fs::path>& files) {
    if (fd_ < 0) return;
    for (const auto& [wd, folder] : folders_) inotify_rm_watch(fd_, wd);
    folders_.clear();
    files_.clear();
    std::set<std::string> folders;
    for (const auto& f : files) {
        const std::string name = canonical_name(f);
        files_.insert(name);
        folders.insert(fs::path(name).parent_path().string());
    }
    for (const auto& folder : folders) {
        const int wd = inotify_add_watch(
            fd_, folder.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_MODIFY | IN_ATTRIB);
        if (wd >= 0) folders_[wd] = folder;
    }
}

bool FolderWatch::changed(std::chrono::milliseconds settle) {
    if (fd_ < 0) return false;
    alignas(inotify_event) char buf[8192];
    for (;;) {
        const ssize_t n = read(fd_, buf, sizeof buf);
        if (n <= 0) break;  // EAGAIN: nothing more now
        for (char* p = buf; p < buf + n;) {
            const auto* e = reinterpret_cast<const inotify_event*>(p);
            auto it = folders_.find(e->wd);
            if (it != folders_.end() && e->len > 0) {
                const std::string name = (it->second / e->name).string();
                if (files_.count(name)) {
                    pending_ = true;
                    last_event_ = std::chrono::steady_clock::now();
                }
            }
            p += sizeof(inotify_event) + e->len;
        }
    }
    if (pending_ && std::chrono::steady_clock::now() - last_event_ >= settle) {
        pending_ = false;
        return true;
    }
    return false;
}

}  // namespace depict::studio
