#include "libshared/error.h"

namespace gv {
namespace {

// A message quotes what files say (a layout name, a keyword, a camera's name): a control character
// there would break the one-line rule (a newline) or drive the terminal (an escape), so each becomes '?'.
std::string one_line(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text;
}

} // namespace

Error::Error(std::string file, std::string reason)
    : std::runtime_error(one_line(file.empty() ? reason : file + ": " + reason)), file_(std::move(file)),
      reason_(one_line(std::move(reason))) {}

} // namespace gv
