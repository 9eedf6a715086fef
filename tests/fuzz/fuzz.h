#pragma once
// What the fuzz targets share. Each target is one file here defining LLVMFuzzerTestOneInput; scripts/fuzz
// links it with libFuzzer (clang, ASan, UBSan) and the ordinary build links it with replay.cpp, which runs
// the committed seeds and regression inputs through it under ctest.
#include "libshared/error.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace gv::fuzz {

// This process's own folder for the inputs, under $TMPDIR, removed at exit.
const std::filesystem::path& folder();

// Writes `bytes` to folder()/name (making the folders on the way) and returns the path: the readers
// take paths, as the tools that call them do.
std::string write(const std::string& name, std::string_view bytes);
inline std::string write(const std::string& name, const std::uint8_t* data, std::size_t size) {
  return write(name, std::string_view(reinterpret_cast<const char*>(data), size));
}

// Runs a reader on a hostile input. Refusing it with gv::Error is the house rule's outcome and passes when
// the reason is one line; any other exception escaping a reader is a bug (a tool would print a bare
// library message), and so is a message of several lines: abort, so that libFuzzer keeps the input.
template <class Read> void read_or_refuse(Read&& read) {
  try {
    read();
  } catch (const gv::Error& e) {
    const std::string what = e.what();
    if (what.empty() || what.find('\n') != std::string::npos) {
      std::fprintf(stderr, "fuzz: an error message of %s:\n%s\n", what.empty() ? "no words" : "several lines",
                   what.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception that is not a gv::Error escaped the reader: %s\n", e.what());
    std::abort();
  }
}

} // namespace gv::fuzz
