#pragma once
// PNG images read with libpng itself: OpenCV's image codecs would bring GDAL and a hundred more shared
// libraries into every tool that reads a capture, a third of a second of start-up per process, per frame.

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <vector>

namespace gv {

enum class PngChannels { grey, bgr };

// An 8-bit image (CV_8UC1 or CV_8UC3 in OpenCV's BGR order) from a PNG of any colour type or depth,
// converted the way cv::imread converts it (16 bits cut to 8, alpha dropped, palettes expanded, colour to
// grey with 0.299 R + 0.587 G + 0.114 B). gv::Error(path, ...) when it is missing, empty, not a PNG,
// truncated or corrupt, with nothing printed on stderr.
cv::Mat read_png(const std::filesystem::path& path, PngChannels channels);

// The width and height in a PNG's header (its IHDR chunk), without decoding the image; nullopt when the
// file cannot be read or does not begin as a PNG.
std::optional<cv::Size> png_size(const std::filesystem::path& path);

} // namespace gv

namespace gv {

// Writes an 8-bit image (CV_8UC1 grey or CV_8UC3 BGR) as a PNG with the settings of OpenCV 4.6's
// cv::imwrite defaults (zlib level 1, the Sub filter, the RLE strategy), so that its files keep their
// bytes. False when the file cannot be written or the image is of another type; the caller names it.
[[nodiscard]] bool write_png(const std::filesystem::path& path, const cv::Mat& image);
// The same PNG's bytes in memory (a texture inside another file, gv-export's glTF); empty when the image
// is of another type.
std::vector<unsigned char> png_bytes(const cv::Mat& image);

} // namespace gv
