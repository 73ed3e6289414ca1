#pragma once
//! \file Whole-file reads and atomic writes.
//!
//! Outputs are written to a temporary file beside the target, flushed and renamed, so a failed
//! run never leaves half a file; a target that is one of the run's inputs is refused.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace depict {

//! \brief Read a whole file, and remember it as an input of this run (protect_input), so no
//! output of the run can replace it. \throw InputError if it is missing or a directory,
//! IoError if it cannot be read. Files over `max_bytes` are an InputError.
std::string read_file(const std::filesystem::path& path,
                      std::uintmax_t max_bytes = std::uintmax_t{1} << 31);

//! \brief Remember that `path` is an input of this run: write_file_atomic refuses to replace it.
void protect_input(const std::filesystem::path& path);
//! \brief Let outputs replace `path` again: a deliberate save over the file being edited (the
//! studio's "save style" over the style it loaded).
void release_input(const std::filesystem::path& path);
//! \brief Forget all protected inputs (tests, and each CLI invocation).
void clear_protected_inputs();
//! \brief Inputs protected while it lives: those protected after its construction are released
//! at its end. A long-lived process (the Python package, a Dask worker) runs each call in one,
//! so a file read by one call can be written by the next and the list does not grow. Scopes
//! nest; concurrent scopes on several threads may release each other's inputs early.
class InputsScope {
  public:
    InputsScope();
    ~InputsScope();
    InputsScope(const InputsScope&) = delete;
    InputsScope& operator=(const InputsScope&) = delete;

  private:
    std::size_t mark_;
};
//! \brief \throw InputError if `target` is a protected input (checked before long work, so a
//! command fails before writing anything).
void check_not_input(const std::filesystem::path& target);

//! \brief Write `data` to `target` through a temporary file and a rename.
//! \throw InputError if target is a protected input or its folder does not exist;
//! IoError if writing fails (the temporary file is removed).
void write_file_atomic(const std::filesystem::path& target, std::string_view data);

}  // namespace depict
