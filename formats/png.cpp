#include "formats/png.h"

#include "libshared/error.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

namespace fs = std::filesystem;

namespace gv {
namespace {

std::vector<unsigned char> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), std::string("cannot open: ") + std::strerror(errno));
  // One read of the file's size: every camera image of every frame comes through here.
  in.seekg(0, std::ios::end);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)));
  in.seekg(0, std::ios::beg);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw Error(path.string(), "cannot read");
  if (bytes.empty()) throw Error(path.string(), "empty file");
  return bytes;
}

bool is_png(const std::vector<unsigned char>& bytes) {
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 8 && std::memcmp(bytes.data(), signature, 8) == 0;
}

struct Source {
  const std::vector<unsigned char>& bytes;
  size_t at = 0;
};

void read_from(png_structp png, png_bytep out, png_size_t size) {
  auto* source = static_cast<Source*>(png_get_io_ptr(png));
  if (size > source->bytes.size() - source->at) png_error(png, "truncated");
  std::memcpy(out, source->bytes.data() + source->at, size);
  source->at += size;
}

// libpng reports errors by longjmp; nothing is printed.
void fail(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void quiet(png_structp, png_const_charp) {}

// Decodes into `image` (allocated here, before the setjmp, so that a longjmp skips no destructor).
bool decode(const std::vector<unsigned char>& bytes, PngChannels channels, cv::Mat& image,
            std::vector<png_bytep>& rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, fail, quiet);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  Source source{bytes};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &source, read_from);
  // Every chunk's CRC checked as libpng reads it, up to IEND: a damaged ancillary chunk is refused too,
  // not dropped with a warning.
  png_set_crc_action(png, PNG_CRC_ERROR_QUIT, PNG_CRC_ERROR_QUIT);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  const int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
  const bool colour = channels == PngChannels::bgr;
  // The transformations, in the order cv::imread sets them up (but 16-bit values rounded to 8 bits).
  if (depth == 16) png_set_scale_16(png); // rounded, v·255/65535, not the high byte
  png_set_strip_alpha(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((type & PNG_COLOR_MASK_COLOR) == 0 && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if ((type & PNG_COLOR_MASK_COLOR) && colour) png_set_bgr(png);
  else if (colour) png_set_gray_to_rgb(png);
  else if (type & PNG_COLOR_MASK_COLOR) png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != width * (colour ? 3u : 1u)) png_error(png, "unexpected layout");
  image.create(int(height), int(width), colour ? CV_8UC3 : CV_8UC1);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.ptr<png_byte>(int(y));
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

} // namespace

cv::Mat read_png(const fs::path& path, PngChannels channels) {
  const std::vector<unsigned char> bytes = read_bytes(path);
  if (!is_png(bytes)) throw Error(path.string(), "not a PNG file");
  cv::Mat image;
  std::vector<png_bytep> rows;
  if (!decode(bytes, channels, image, rows) || image.empty()) {
    // A file cut short has lost its last chunk: say so, where a damaged one is only corrupt or truncated.
    static const unsigned char iend[4] = {'I', 'E', 'N', 'D'};
    if (std::search(bytes.begin(), bytes.end(), iend, iend + 4) == bytes.end())
      throw Error(path.string(), "truncated PNG (no IEND chunk)");
    throw Error(path.string(), "corrupt or truncated PNG");
  }
  return image;
}

} // namespace gv

namespace gv {
namespace {

struct File {
  std::FILE* f;
  ~File() {
    if (f) std::fclose(f);
  }
};

void append(png_structp png, png_bytep data, png_size_t length) {
  auto* memory = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  memory->insert(memory->end(), data, data + length);
}

// Encodes into an open file, or into `memory` when `out` is null; the rows are gathered before the
// setjmp, so that a longjmp skips no destructor.
bool encode(std::FILE* out, std::vector<unsigned char>* memory, const cv::Mat& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, fail, quiet);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  if (out) {
    png_init_io(png, out);
  } else {
    png_set_write_fn(png, memory, append, nullptr);
  }
  // cv::imwrite's defaults, tuned by OpenCV for speed.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, 3); // Z_RLE
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows), 8,
               image.channels() == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_bgr(png);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

} // namespace

std::optional<cv::Size> png_size(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24];
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return std::nullopt;
  if (!is_png(std::vector<unsigned char>(h, h + 8)) || std::memcmp(h + 12, "IHDR", 4) != 0) return std::nullopt;
  auto be32 = [&](int at) {
    return int((unsigned(h[at]) << 24) | (unsigned(h[at + 1]) << 16) | (unsigned(h[at + 2]) << 8) |
               unsigned(h[at + 3]));
  };
  const cv::Size size(be32(16), be32(20));
  if (size.width <= 0 || size.height <= 0) return std::nullopt;
  return size;
}

bool write_png(const fs::path& path, const cv::Mat& image) {
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3)) return false;
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.ptr<unsigned char>(y));
  File out{std::fopen(path.c_str(), "wb")};
  if (!out.f) return false;
  if (!encode(out.f, nullptr, image, rows)) return false;
  const bool flushed = std::fflush(out.f) == 0 && !std::ferror(out.f);
  const bool closed = std::fclose(out.f) == 0;
  out.f = nullptr;
  return flushed && closed;
}

std::vector<unsigned char> png_bytes(const cv::Mat& image) {
  std::vector<unsigned char> memory;
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3)) return memory;
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.ptr<unsigned char>(y));
  if (!encode(nullptr, &memory, image, rows)) memory.clear();
  return memory;
}

} // namespace gv
