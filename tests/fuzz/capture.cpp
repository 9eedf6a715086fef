// A capture tree through Capture, as gv-key and gv-hull read it: motions, frame count, a camera's frames
// and masks. The first byte says what the rest is: a camera's video (.avi, .mkv or .mp4, any container
// and codec libav knows), a frame's PNG, a mask's PNG, or cameras.yaml itself; the other files are those
// of a sound capture of one 8×8 camera.
#include "formats/capture.h"
#include "tests/fuzz/fuzz.h"

#include <algorithm>

namespace {

gv::Rig one_camera() {
  gv::Camera c;
  c.name = "cam0";
  c.width = c.height = 8;
  c.K << 8, 0, 3.5, 0, 8, 3.5, 0, 0, 1;
  c.R.setIdentity();
  c.t = Eigen::Vector3d(0, 0, 3);
  gv::Rig rig;
  rig.cameras = {c};
  return rig;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  namespace fs = std::filesystem;
  const fs::path dir = gv::fuzz::folder() / "capture";
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  const int kind = data[0] % 4;
  const char* extension[] = {".avi", ".mkv", ".mp4"};
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (kind == 3) {
    gv::fuzz::write("capture/cameras.yaml", bytes);
    gv::fuzz::write("capture/walk/cam0/0000.png", "");
  } else {
    gv::write_rig(one_camera(), (dir / "cameras.yaml").string());
    if (kind == 0) gv::fuzz::write("capture/walk/cam0" + std::string(extension[data[0] / 4 % 3]), bytes);
    if (kind == 1) gv::fuzz::write("capture/walk/cam0/0000.png", bytes);
    if (kind == 2) gv::fuzz::write("capture/walk/mask/cam0/0000.png", bytes);
  }
  gv::fuzz::read_or_refuse([&] {
    const gv::Capture capture(dir);
    for (const std::string& motion : capture.motions()) {
      const int frames = std::min(capture.frame_count(motion), 3);
      for (int f = 0; f < frames; ++f) {
        gv::fuzz::read_or_refuse([&] { capture.image(motion, 0, f); });
        gv::fuzz::read_or_refuse([&] { capture.mask(motion, 0, f); });
      }
    }
  });
  return 0;
}
