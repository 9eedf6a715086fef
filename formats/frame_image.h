#pragma once
// Camera frames in the formats studios write besides PNG: JPEG, TIFF, DPX, OpenEXR (any case of the
// extension), 8- or 16-bit integer or float, read through OpenImageIO. OpenImageIO and the libraries
// it pulls in live in a module (gv-frame-image.so, beside the tools in ../lib/gv/) that is loaded the
// first time a capture holds such a frame, so that PNG captures keep their start-up time.
//
// Integer frames keep their code values, scaled to 8 bits with rounding; float frames (OpenEXR, float
// TIFF) hold linear light and are encoded with the sRGB curve first, as a camera's 8-bit output is.
#include <opencv2/core.hpp>

#include <filesystem>

namespace gv {

// The extensions of frames read by read_frame_image, lower case with the dot: ".jpg", ".exr", ...
extern const char* const frame_image_extensions[6];
// Whether PATH's extension, in any case, is one of them.
bool is_frame_image_extension(const std::filesystem::path& path);

// 8-bit BGR. Throws gv::Error(path, reason) for a file it cannot read, and when the module cannot be
// loaded.
cv::Mat read_frame_image(const std::filesystem::path& path);

// Any camera frame stored as an image: read_frame_image for the extensions above, formats/png (no module
// to load) for everything else, which is then refused unless it is a PNG. 8-bit BGR; gv::Error(path,
// reason). The capture's frames and gv-key's single images come through here.
cv::Mat read_image_file(const std::filesystem::path& path);

} // namespace gv
