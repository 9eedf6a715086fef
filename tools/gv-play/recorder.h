#pragma once
// --record: what the player shows as a lossless video (AVI, FFV1, bgr0), written to a temporary file and
// renamed into place by finish(), so that an interrupted run leaves nothing behind.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gv {

class Recorder {
public:
  Recorder(const std::string& path, int width, int height, double fps);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // One frame of RGB rows from the top.
  void add(const std::vector<std::uint8_t>& rgb);
  void finish();

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace gv
