#pragma once
// A binary glTF 2.0 file (.glb) put together in memory: the JSON document and the one binary buffer
// that its buffer views cut up. The container only; what the document says is export.cpp's.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace gv {

class Glb {
public:
  nlohmann::ordered_json document = nlohmann::ordered_json::object();

  // Appends `item` to the document's top-level array `array` ("nodes", "accessors", ...); its index.
  int add(const std::string& array, nlohmann::ordered_json item);
  // Appends bytes to the buffer, 4-byte aligned as glTF asks of every view, as a new buffer view; its
  // index. target: 34962 (vertex attributes), 34963 (indices) or 0; stride 0: tightly packed.
  int add_view(const void* data, std::size_t bytes, int target = 0, int stride = 0);
  std::size_t buffer_bytes() const { return buffer_.size(); }
  // Writes the file: the 12-byte header, the JSON chunk (padded with spaces) and the BIN chunk (with
  // zeros), the buffer straight from memory; returns its bytes. Throws gv::Error naming `path` past
  // glTF's 4 GiB.
  std::size_t write(std::ostream& out, const std::string& path);

private:
  std::vector<unsigned char> buffer_;
};

} // namespace gv
