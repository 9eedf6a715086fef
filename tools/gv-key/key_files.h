#pragma once
// gv-key's stage on files: one image keyed into one mask, or every camera of a capture's frame keyed
// into the capture's masks (MOTION/mask/CAMERA/FRAME.png). Masks are written atomically, 8-bit PNG,
// 255 = person.
#include "tools/gv-key/key.h"

#include <string>

namespace gv::key {

// The image at `input` (PNG, JPEG, TIFF, DPX or OpenEXR, read as the capture reads its frames) keyed
// into the mask at `output`, against the clean plate image at `plate` unless it is empty. Throws gv::Error(file, reason).
void key_image_file(const std::string& input, const std::string& output, const std::string& plate,
                    const KeyOptions& options);

// Every camera of frame `frame` of `motion` in the capture at `capture`, against frame 0 of the motion
// `plate` unless it is empty, the cameras in parallel. Each camera that fails is reported on stderr
// (gv-key: FILE: reason) but the last, which is thrown as gv::Error once every camera has been tried.
void key_capture_frame(const std::string& capture, const std::string& motion, int frame, const std::string& plate,
                       const KeyOptions& options);

} // namespace gv::key
