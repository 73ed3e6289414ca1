#pragma once
//! \file Typed errors thrown at the API edge (DESIGN.md "Conventions").
//!
//! The CLI maps InputError and IoError to exit code 2 and everything else to 1, printing
//! `depict: error: FILE:LINE: reason`.

#include <stdexcept>
#include <string>

namespace depict {

//! \brief Base of every error depict throws on purpose.
class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

//! \brief Bad user data: a file that does not parse, a value out of range, a bad option.
//! Carries the file and line (0 when unknown) so the message points at the problem.
class InputError : public Error {
  public:
    InputError(std::string file, int line, std::string reason)
        : Error(format(file, line, reason)),
          file_(std::move(file)),
          line_(line),
          reason_(std::move(reason)) {}
    explicit InputError(std::string reason) : InputError("", 0, std::move(reason)) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& reason() const { return reason_; }

  private:
    static std::string format(const std::string& file, int line, const std::string& reason);
    std::string file_;
    int line_ = 0;
    std::string reason_;
};

//! \brief Reading or writing a file failed for a reason outside the data (permissions, disk).
class IoError : public Error {
  public:
    explicit IoError(const std::string& what) : Error(what) {}
};

//! \brief OpenGL could not be initialised, or a shader/program/framebuffer failed.
class GlError : public Error {
  public:
    explicit GlError(const std::string& what) : Error(what) {}
};

//! \brief An internal invariant did not hold (a bug in depict, not in the input).
class InternalError : public Error {
  public:
    explicit InternalError(const std::string& what) : Error(what) {}
};

//! \brief The caller asked for the work to stop (a progress observer said so: Ctrl-C in Python).
class Cancelled : public Error {
  public:
    Cancelled() : Error("cancelled") {}
};

}  // namespace depict
