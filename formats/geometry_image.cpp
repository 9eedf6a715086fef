#include "formats/geometry_image.h"

#include "formats/file_kind.h"
#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/octahedral.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include <Imath/half.h>

namespace gv {
namespace {

constexpr int max_size = 16385; // 2^14 + 1: far beyond any character, small enough to allocate

// The first line of an OpenEXR exception's message: some span several lines.
std::string first_line(const std::exception& e) {
  std::string what = e.what();
  return what.substr(0, what.find('\n'));
}

// The first channel named one of `names`, if any.
std::optional<std::string> find_channel(const Imf::ChannelList& channels, std::initializer_list<std::string> names) {
  for (const auto& name : names)
    if (channels.findChannel(name)) return name;
  return std::nullopt;
}

// The three channels of a vector attribute X/Y/Z, in any of the spellings gv reads.
std::optional<std::array<std::string, 3>> find_vector(const Imf::ChannelList& channels, const std::string& base) {
  std::array<std::string, 3> names;
  const char* upper[] = {"X", "Y", "Z"};
  const char* lower[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    auto c = find_channel(channels, {base + "." + upper[k], base + "." + lower[k], base + lower[k], base + upper[k]});
    if (!c) return std::nullopt;
    names[k] = *c;
  }
  return names;
}

std::string string_attribute(const Imf::Header& header, const char* name, const std::string& otherwise) {
  auto* a = header.findTypedAttribute<Imf::StringAttribute>(name);
  return a ? a->value() : otherwise;
}

// Points `channels` of `frame` at the x, y, z of `out` (N·N vectors, row-major), as float whatever the
// file stores: OpenEXR converts half to float as it reads.
void add_slices(Imf::FrameBuffer& frame, const std::array<std::string, 3>& channels, std::vector<Eigen::Vector3f>& out,
                const Imath::Box2i& window, int N) {
  out.resize(static_cast<std::size_t>(N) * N);
  const std::size_t x_stride = sizeof(Eigen::Vector3f), y_stride = x_stride * N;
  // OpenEXR addresses pixel (x, y) of the data window at base + x·x_stride + y·y_stride.
  auto* origin = reinterpret_cast<char*>(out.data()) -
                 static_cast<std::ptrdiff_t>(window.min.x) * static_cast<std::ptrdiff_t>(x_stride) -
                 static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(y_stride);
  for (int k = 0; k < 3; ++k)
    frame.insert(channels[k], Imf::Slice(Imf::FLOAT, origin + k * sizeof(float), x_stride, y_stride));
}

// Every channel that is not one of the vector attributes already read, as float N·N values.
void add_further_channels(Imf::FrameBuffer& frame, const Imf::ChannelList& channels,
                          const std::vector<std::string>& taken,
                          std::map<std::string, std::vector<float>>& out, const Imath::Box2i& window, int N) {
  for (auto c = channels.begin(); c != channels.end(); ++c) {
    std::string name = c.name();
    if (std::find(taken.begin(), taken.end(), name) != taken.end()) continue;
    auto& values = out[name];
    values.resize(static_cast<std::size_t>(N) * N);
    auto* origin = reinterpret_cast<char*>(values.data()) -
                   static_cast<std::ptrdiff_t>(window.min.x) * static_cast<std::ptrdiff_t>(sizeof(float)) -
                   static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(sizeof(float) * N);
    frame.insert(name, Imf::Slice(Imf::FLOAT, origin, sizeof(float), sizeof(float) * N));
  }
}

// A limit on the memory a file may ask for, against its size: a geometry image of a surface does not
// compress to less than 1/512 of the memory it takes here, so a file that claims more is damaged or
// hostile, and is refused before anything is allocated. Below the floor every file is read.
constexpr std::uintmax_t memory_floor = std::uintmax_t(256) << 20, compression_limit = 512;

struct ExrLayout {
  Imath::Box2i window;
  bool have_window = false;
  std::size_t pixel_bytes = 0; // per pixel, over every channel of the file
};

// OpenEXR's InputFile trusts its header: it allocates attribute values, the line offset table and the
// line buffers from sizes found there before anything can be checked, so a header of a few bytes can
// cost gigabytes. The header is walked here first (version flags, then per attribute a name, a type, a
// size and the value, up to an empty name), every size against the bytes the file holds.
ExrLayout read_exr_layout(const std::string& path, std::ifstream& in, std::uintmax_t file_size) {
  auto truncated = [&] { return Error(path, "truncated or damaged OpenEXR header"); };
  std::uintmax_t pos = 4;
  auto read = [&](void* out, std::size_t bytes) {
    if (pos + bytes > file_size || !in.read(static_cast<char*>(out), static_cast<std::streamsize>(bytes)))
      throw truncated();
    pos += bytes;
  };
  auto read_name = [&](std::size_t longest) {
    std::string name;
    for (char c = 0;;) {
      read(&c, 1);
      if (c == 0) return name;
      if (name.size() == longest) throw truncated();
      name += c;
    }
  };
  in.seekg(4);
  std::uint32_t version = 0;
  read(&version, 4);
  if ((version & 0xff) != 2) throw Error(path, "OpenEXR version " + std::to_string(version & 0xff) + ", not 2");
  if (version & (0x200 | 0x800 | 0x1000))
    throw Error(path, "a tiled, deep or multi-part OpenEXR file; a geometry image is a single-part scanline image");
  const std::size_t longest = version & 0x400 ? 255 : 31;
  ExrLayout layout;
  for (;;) {
    const std::string name = read_name(longest);
    if (name.empty()) break;
    const std::string type = read_name(longest);
    std::int32_t size = 0;
    read(&size, 4);
    if (size < 0 || pos + std::uintmax_t(size) > file_size) throw truncated();
    if (name == "dataWindow" && type == "box2i" && size == 16) {
      std::int32_t box[4];
      read(box, sizeof box);
      layout.window = Imath::Box2i(Imath::V2i(box[0], box[1]), Imath::V2i(box[2], box[3]));
      layout.have_window = true;
    } else if (name == "channels" && type == "chlist") {
      // Per channel: a name, the pixel type (0 uint, 1 half, 2 float), 12 more bytes; an empty name ends.
      const std::uintmax_t end = pos + std::uintmax_t(size);
      while (pos < end) {
        if (read_name(longest).empty()) break;
        std::int32_t type_and_rest[4];
        read(type_and_rest, sizeof type_and_rest);
        layout.pixel_bytes += type_and_rest[0] == 1 ? 2 : 4;
      }
      if (pos != end) throw truncated();
    } else {
      pos += std::uintmax_t(size);
      in.seekg(static_cast<std::streamoff>(pos));
    }
  }
  if (!layout.have_window) throw Error(path, "no data window in the OpenEXR header");
  return layout;
}

// The image's size from its data window, refused when it is no geometry image or would need more memory
// than the file can hold.
int checked_size(const std::string& path, const ExrLayout& layout, std::uintmax_t file_size) {
  const Imath::Box2i& window = layout.window;
  const long long width = static_cast<long long>(window.max.x) - window.min.x + 1,
                  height = static_cast<long long>(window.max.y) - window.min.y + 1;
  if (width <= 0 || height <= 0) throw Error(path, std::to_string(width) + "×" + std::to_string(height) + " image");
  if (width != height)
    throw Error(path, "not square (" + std::to_string(width) + "×" + std::to_string(height) +
                          "): a geometry image is N×N");
  if (width > max_size) throw Error(path, "absurd size " + std::to_string(width));
  if (width < 3 || width % 2 == 0)
    throw Error(path, "size " + std::to_string(width) + ": the octahedral layout needs an odd N ≥ 3");
  // The file's pixels as OpenEXR holds them, and up to three float vectors here.
  const std::uintmax_t memory = std::uintmax_t(width * width) * (layout.pixel_bytes + 3 * sizeof(Eigen::Vector3f));
  if (memory > memory_floor && memory / compression_limit > file_size)
    throw Error(path, std::to_string(width) + "×" + std::to_string(width) + " pixels would take " +
                          std::to_string(memory >> 20) + " MiB, from a file of " + std::to_string(file_size) +
                          " bytes: damaged");
  return static_cast<int>(width);
}

} // namespace

int GeometryImage::level() const {
  int n = size - 1;
  if (n < 1 || (n & (n - 1)) != 0) return -1;
  int k = 0;
  while ((1 << k) < n) ++k;
  return k;
}

std::vector<Eigen::Vector3f> vector_channels(const GeometryImage& image, const std::string& layer) {
  std::array<const std::vector<float>*, 3> axes{};
  const char* names[] = {".X", ".Y", ".Z"};
  for (int k = 0; k < 3; ++k) {
    auto c = image.channels.find(layer + names[k]);
    if (c == image.channels.end()) return {};
    axes[k] = &c->second;
  }
  std::vector<Eigen::Vector3f> out(axes[0]->size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {(*axes[0])[i], (*axes[1])[i], (*axes[2])[i]};
  return out;
}

void set_vector_channels(GeometryImage& image, const std::string& layer, const std::vector<Eigen::Vector3f>& values) {
  const char* names[] = {".X", ".Y", ".Z"};
  for (int k = 0; k < 3; ++k) {
    auto& c = image.channels[layer + names[k]];
    c.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) c[i] = values[i][k];
  }
}

GeometryImage read_geometry_image(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder");
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  if (file_size == 0) throw Error(path, "empty file");
  int size = 0;
  {
    char magic[8] = {};
    std::ifstream in(path, std::ios::binary);
    in.read(magic, sizeof magic);
    std::string_view first(magic, static_cast<std::size_t>(in.gcount()));
    if (first.substr(0, 4) != std::string_view("\x76\x2f\x31\x01", 4))
      throw Error(path, "not an OpenEXR file" + file_kind_note(first));
    in.clear();
    size = checked_size(path, read_exr_layout(path, in, file_size), file_size);
  }
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    if (window.max.x - window.min.x + 1 != size || window.max.y - window.min.y + 1 != size)
      throw Error(path, "OpenEXR reads another data window than its header's");
    std::string layout = string_attribute(header, "gv:layout", "octahedral");
    if (layout != "octahedral") throw Error(path, "layout \"" + layout + "\", not octahedral");
    const Imf::ChannelList& channels = header.channels();
    auto p = find_vector(channels, "P");
    if (!p) throw Error(path, "no position channels (P.X P.Y P.Z)");

    GeometryImage image;
    image.size = size;
    image.units = string_attribute(header, "gv:units", "m");
    Imf::FrameBuffer frame;
    add_slices(frame, *p, image.position, window, image.size);
    if (auto n = find_vector(channels, "N")) add_slices(frame, *n, image.normal, window, image.size);
    auto r = find_channel(channels, {"R", "r"}), g = find_channel(channels, {"G", "g"}),
         b = find_channel(channels, {"B", "b"});
    if (r && g && b) add_slices(frame, {*r, *g, *b}, image.colour, window, image.size);
    std::vector<std::string> taken(p->begin(), p->end());
    if (auto n = find_vector(channels, "N")) taken.insert(taken.end(), n->begin(), n->end());
    if (r && g && b) taken.insert(taken.end(), {*r, *g, *b});
    add_further_channels(frame, channels, taken, image.channels, window, image.size);
    for (auto a = header.begin(); a != header.end(); ++a) {
      std::string name = a.name();
      auto* value = dynamic_cast<const Imf::StringAttribute*>(&a.attribute());
      if (value && name.rfind("gv:", 0) == 0 && name != "gv:units" && name != "gv:layout")
        image.attributes[name.substr(3)] = value->value();
    }
    file.setFrameBuffer(frame);
    try {
      file.readPixels(window.min.y, window.max.y);
    } catch (const std::exception& e) {
      throw Error(path, "cannot read the pixels (truncated or damaged?): " + first_line(e));
    }
    for (std::size_t i = 0; i < image.position.size(); ++i)
      if (!image.position[i].allFinite())
        throw Error(path, "position at row " + std::to_string(i / image.size) + ", column " +
                              std::to_string(i % image.size) + " is not finite");
    return image;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path, "not a readable OpenEXR file (" + first_line(e) + ")");
  }
}

void write_geometry_image(const GeometryImage& image, const std::string& path) {
  int N = image.size;
  std::size_t count = static_cast<std::size_t>(N) * N;
  if (N < 3 || N % 2 == 0) throw Error(path, "size " + std::to_string(N) + ": the octahedral layout needs an odd N ≥ 3");
  if (image.position.size() != count) throw Error(path, "position count does not match the size");
  bool has_normal = !image.normal.empty(), has_colour = !image.colour.empty();
  if (has_normal && image.normal.size() != count) throw Error(path, "normal count does not match the size");
  if (has_colour && image.colour.size() != count) throw Error(path, "colour count does not match the size");

  Imf::Header header(N, N);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.insert("gv:size", Imf::IntAttribute(N));
  header.insert("gv:level", Imf::IntAttribute(image.level()));
  header.insert("gv:units", Imf::StringAttribute(image.units));
  header.insert("gv:layout", Imf::StringAttribute("octahedral"));
  header.insert("Software", Imf::StringAttribute(provenance()));
  for (const auto& [name, value] : image.attributes) {
    if (name.empty() || name == "units" || name == "layout" || name == "size" || name == "level")
      throw Error(path, "attribute \"gv:" + name + "\" is not one the writer may take");
    header.insert("gv:" + name, Imf::StringAttribute(value));
  }

  // Positions in float32 straight from the image; normals and colours converted to half beforehand.
  Imf::FrameBuffer frame;
  const std::size_t vec3 = sizeof(Eigen::Vector3f);
  auto* position = reinterpret_cast<const char*>(image.position.data());
  const char* axes[] = {"P.X", "P.Y", "P.Z"};
  for (int k = 0; k < 3; ++k) {
    header.channels().insert(axes[k], Imf::Channel(Imf::FLOAT));
    frame.insert(axes[k], Imf::Slice(Imf::FLOAT, const_cast<char*>(position) + k * sizeof(float), vec3, vec3 * N));
  }
  std::vector<std::array<Imath::half, 6>> halves(has_normal || has_colour ? count : 0);
  auto add_half = [&](const std::vector<Eigen::Vector3f>& values, int at, std::array<const char*, 3> names) {
    for (std::size_t i = 0; i < count; ++i)
      for (int k = 0; k < 3; ++k) halves[i][at + k] = Imath::half(values[i][k]);
    for (int k = 0; k < 3; ++k) {
      header.channels().insert(names[k], Imf::Channel(Imf::HALF));
      frame.insert(names[k], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(&halves[0][at + k]),
                                        sizeof(halves[0]), sizeof(halves[0]) * N));
    }
  };
  if (has_normal) add_half(image.normal, 0, {"N.X", "N.Y", "N.Z"});
  if (has_colour) add_half(image.colour, 3, {"R", "G", "B"});
  for (const auto& [name, values] : image.channels) {
    if (values.size() != count) throw Error(path, "channel " + name + ": value count does not match the size");
    if (header.channels().findChannel(name)) throw Error(path, "channel " + name + " given twice");
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    frame.insert(name, Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(values.data())),
                                  sizeof(float), sizeof(float) * N));
  }

  AtomicOutput output(path);
  try {
    Imf::OutputFile file(output.temp_path().c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(N);
  } catch (const std::exception& e) {
    throw Error(path, "cannot write: " + first_line(e));
  }
  output.commit();
}

MeshArrays geometry_image_arrays(const GeometryImage& image) {
  auto matrix = [](const std::vector<Eigen::Vector3f>& values) {
    Eigen::MatrixX3d out(static_cast<Eigen::Index>(values.size()), 3);
    for (std::size_t i = 0; i < values.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = values[i].cast<double>().transpose();
    return out;
  };
  MeshArrays out;
  out.V = matrix(image.position);
  out.N = matrix(image.normal);
  out.C.resize(static_cast<Eigen::Index>(image.colour.size()), 3);
  for (std::size_t i = 0; i < image.colour.size(); ++i) out.C.row(static_cast<Eigen::Index>(i)) = image.colour[i].transpose();
  const std::vector<std::array<int, 3>> triangles = octahedral_triangles(image.size);
  out.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) out.F(static_cast<Eigen::Index>(f), k) = triangles[f][static_cast<std::size_t>(k)];
  return out;
}

} // namespace gv
