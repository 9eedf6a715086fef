#include "formats/geometry_image.h"

#include "libshared/atomic_output.h"
#include "libshared/cli.h"
#include "libshared/error.h"

#include <OpenImageIO/imageio.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <optional>

namespace gv {
namespace {

constexpr int max_size = 16385; // 2^14 + 1: far beyond any character, small enough to allocate

// Index of the first channel named one of `names`, if any.
std::optional<int> find_channel(const OIIO::ImageSpec& spec, std::initializer_list<const char*> names) {
  for (const char* name : names)
    for (int c = 0; c < spec.nchannels; ++c)
      if (spec.channelnames[c] == name) return c;
  return std::nullopt;
}

// The three channels of a vector attribute X/Y/Z, in any of the spellings gv reads.
std::optional<std::array<int, 3>> find_vector(const OIIO::ImageSpec& spec, const std::string& base) {
  std::array<int, 3> index{};
  const char* upper[] = {"X", "Y", "Z"};
  const char* lower[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    std::string dotted = base + "." + upper[k], dotted_lower = base + "." + lower[k],
                bare = base + upper[k], bare_lower = base + lower[k];
    auto c = find_channel(spec, {dotted.c_str(), dotted_lower.c_str(), bare_lower.c_str(), bare.c_str()});
    if (!c) return std::nullopt;
    index[k] = *c;
  }
  return index;
}

std::vector<Eigen::Vector3f> gather(const std::vector<float>& pixels, int nchannels, std::array<int, 3> c) {
  std::size_t count = pixels.size() / nchannels;
  std::vector<Eigen::Vector3f> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const float* p = &pixels[i * nchannels];
    out[i] = {p[c[0]], p[c[1]], p[c[2]]};
  }
  return out;
}

} // namespace

int GeometryImage::level() const {
  int n = size - 1;
  if (n < 1 || (n & (n - 1)) != 0) return -1;
  int k = 0;
  while ((1 << k) < n) ++k;
  return k;
}

GeometryImage read_geometry_image(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder");
  if (std::filesystem::file_size(path, ec) == 0) throw Error(path, "empty file");

  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    throw Error(path, "not a readable image" + (why.empty() ? std::string() : " (" + why + ")"));
  }
  if (std::string(in->format_name()) != "openexr")
    throw Error(path, std::string("not an OpenEXR file (it is ") + in->format_name() + ")");
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0)
    throw Error(path, std::to_string(spec.width) + "×" + std::to_string(spec.height) + " image");
  if (spec.width != spec.height)
    throw Error(path, "not square (" + std::to_string(spec.width) + "×" + std::to_string(spec.height) +
                          "): a geometry image is N×N");
  if (spec.width > max_size) throw Error(path, "absurd size " + std::to_string(spec.width));
  if (spec.width < 3 || spec.width % 2 == 0)
    throw Error(path, "size " + std::to_string(spec.width) + ": the octahedral layout needs an odd N ≥ 3");
  std::string layout = spec.get_string_attribute("gv:layout", "octahedral");
  if (layout != "octahedral") throw Error(path, "layout \"" + layout + "\", not octahedral");
  auto p = find_vector(spec, "P");
  if (!p) throw Error(path, "no position channels (P.X P.Y P.Z)");

  GeometryImage image;
  image.size = spec.width;
  image.units = spec.get_string_attribute("gv:units", "m");
  std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data())) {
    std::string why = in->geterror();
    throw Error(path, "cannot read the pixels (truncated or damaged?)" +
                          (why.empty() ? std::string() : ": " + why.substr(0, why.find('\n'))));
  }
  image.position = gather(pixels, spec.nchannels, *p);
  for (std::size_t i = 0; i < image.position.size(); ++i)
    if (!image.position[i].allFinite())
      throw Error(path, "position at row " + std::to_string(i / image.size) + ", column " +
                            std::to_string(i % image.size) + " is not finite");
  if (auto n = find_vector(spec, "N")) image.normal = gather(pixels, spec.nchannels, *n);
  auto r = find_channel(spec, {"R", "r"}), g = find_channel(spec, {"G", "g"}), b = find_channel(spec, {"B", "b"});
  if (r && g && b) image.colour = gather(pixels, spec.nchannels, {*r, *g, *b});
  return image;
}

void write_geometry_image(const GeometryImage& image, const std::string& path) {
  int N = image.size;
  std::size_t count = static_cast<std::size_t>(N) * N;
  if (N < 3 || N % 2 == 0) throw Error(path, "size " + std::to_string(N) + ": the octahedral layout needs an odd N ≥ 3");
  if (image.position.size() != count) throw Error(path, "position count does not match the size");
  bool has_normal = !image.normal.empty(), has_colour = !image.colour.empty();
  if (has_normal && image.normal.size() != count) throw Error(path, "normal count does not match the size");
  if (has_colour && image.colour.size() != count) throw Error(path, "colour count does not match the size");

  std::vector<std::string> names{"P.X", "P.Y", "P.Z"};
  std::vector<OIIO::TypeDesc> formats(3, OIIO::TypeDesc::FLOAT);
  if (has_normal) {
    names.insert(names.end(), {"N.X", "N.Y", "N.Z"});
    formats.insert(formats.end(), 3, OIIO::TypeDesc::HALF);
  }
  if (has_colour) {
    names.insert(names.end(), {"R", "G", "B"});
    formats.insert(formats.end(), 3, OIIO::TypeDesc::HALF);
  }
  int nchannels = static_cast<int>(names.size());
  OIIO::ImageSpec spec(N, N, nchannels, OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.channelformats = formats;
  spec.attribute("compression", "zip");
  spec.attribute("gv:size", N);
  spec.attribute("gv:level", image.level());
  spec.attribute("gv:units", image.units);
  spec.attribute("gv:layout", "octahedral");
  spec.attribute("Software", provenance());
  // OpenImageIO stamps the current time as the EXR's capDate unless one is given: an empty one keeps
  // the bytes the same from one run to the next.
  spec.attribute("DateTime", "");

  std::vector<float> pixels(count * nchannels);
  for (std::size_t i = 0; i < count; ++i) {
    float* p = &pixels[i * nchannels];
    for (int k = 0; k < 3; ++k) p[k] = image.position[i][k];
    int at = 3;
    if (has_normal)
      for (int k = 0; k < 3; ++k) p[at++] = image.normal[i][k];
    if (has_colour)
      for (int k = 0; k < 3; ++k) p[at++] = image.colour[i][k];
  }

  AtomicOutput output(path);
  auto out = OIIO::ImageOutput::create(output.temp_path().string());
  if (!out) throw Error(path, "cannot write OpenEXR: " + OIIO::geterror());
  if (!out->open(output.temp_path().string(), spec) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close())
    throw Error(path, "cannot write: " + out->geterror());
  output.commit();
}

} // namespace gv
