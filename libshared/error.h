#pragma once
// The two kinds of failure every gv tool reports: bad input (exit 1) and bad usage (exit 2).
#include <stdexcept>
#include <string>

namespace gv {

// A problem with one file: reported as "gv-x: FILE: reason", exit status 1.
// `file` may be empty when no single file is to blame; the line is then "gv-x: reason".
class Error : public std::runtime_error {
public:
  Error(std::string file, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

private:
  std::string file_, reason_;
};

// A problem with the command line that the option parser cannot see (conflicting options, a missing
// --frame for a capture, ...): reported as "gv-x: reason", exit status 2.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace gv
