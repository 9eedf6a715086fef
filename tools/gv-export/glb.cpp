#include "tools/gv-export/glb.h"

#include "libshared/error.h"

#include <cstdint>
#include <limits>

namespace gv {

namespace {

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<unsigned char>(v >> (8 * k)));
}

} // namespace

int Glb::add(const std::string& array, nlohmann::ordered_json item) {
  nlohmann::ordered_json& a = document[array];
  if (a.is_null()) a = nlohmann::ordered_json::array();
  a.push_back(std::move(item));
  return static_cast<int>(a.size()) - 1;
}

int Glb::add_view(const void* data, std::size_t bytes, int target, int stride) {
  buffer_.resize((buffer_.size() + 3) / 4 * 4, 0);
  nlohmann::ordered_json view = {{"buffer", 0}, {"byteOffset", buffer_.size()}, {"byteLength", bytes}};
  if (stride > 0) view["byteStride"] = stride;
  if (target > 0) view["target"] = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer_.insert(buffer_.end(), p, p + bytes);
  return add("bufferViews", std::move(view));
}

std::size_t Glb::write(std::ostream& out, const std::string& path) {
  buffer_.resize((buffer_.size() + 3) / 4 * 4, 0);
  document["buffers"] = nlohmann::ordered_json::array({{{"byteLength", buffer_.size()}}});
  std::string json = document.dump();
  json.resize((json.size() + 3) / 4 * 4, ' ');
  std::size_t total = 12 + 8 + json.size() + 8 + buffer_.size();
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw Error(path, "would be " + std::to_string(total >> 20) + " MiB, past glTF's 4 GiB (try a smaller --size)");
  std::vector<unsigned char> head;
  put32(head, 0x46546C67); // "glTF"
  put32(head, 2);
  put32(head, static_cast<std::uint32_t>(total));
  put32(head, static_cast<std::uint32_t>(json.size()));
  put32(head, 0x4E4F534A); // "JSON"
  out.write(reinterpret_cast<const char*>(head.data()), static_cast<std::streamsize>(head.size()));
  out.write(json.data(), static_cast<std::streamsize>(json.size()));
  head.clear();
  put32(head, static_cast<std::uint32_t>(buffer_.size()));
  put32(head, 0x004E4942); // "BIN"
  out.write(reinterpret_cast<const char*>(head.data()), static_cast<std::streamsize>(head.size()));
  out.write(reinterpret_cast<const char*>(buffer_.data()), static_cast<std::streamsize>(buffer_.size()));
  return total;
}

} // namespace gv
