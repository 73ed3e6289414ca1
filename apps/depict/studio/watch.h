#pragma once
//! \file Hot reload: watch the folders of a set of files (not the files: editors that save by
//! writing a new file and renaming it over the old one replace the inode) and report when one
//! of the files was written, created, moved in or replaced. Linux inotify, non-blocking.

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace depict::studio {

class FolderWatch {
  public:
    FolderWatch();
    ~FolderWatch();
    FolderWatch(const FolderWatch&) = delete;
    FolderWatch& operator=(const FolderWatch&) = delete;

    //! \brief Watch exactly these files from now on (their folders are watched).
    void set_files(const std::vector<std::filesystem::path>& files);
    //! \brief Whether a watched file changed since the last call. A change is reported once the
    //! file has been quiet for `settle` (a burst of writes is one change).
    bool changed(std::chrono::milliseconds settle = std::chrono::milliseconds(60));
    bool active() const { return fd_ >= 0; }

  private:
    int fd_ = -1;
    std::map<int, std::filesystem::path> folders_;  // watch descriptor → folder
    std::set<std::string> files_;                   // canonical paths
    bool pending_ = false;
    std::chrono::steady_clock::time_point last_event_;
};

}  // namespace depict::studio
