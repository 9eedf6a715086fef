// geometry_video_bench FRAME.exr...: encode and decode speed (frames per second) and size (bytes per
// frame) of a geometry video of the given frames, in 16-bit and in the paper's mode. The frames are
// read into memory first, so that only the codec is timed. Rows "name<TAB>value<TAB>unit" on stdout.
#include "formats/geometry_image.h"
#include "formats/geometry_video.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void run(const std::vector<gv::GeometryImage>& frames, bool paper, const std::string& path) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const auto& f : frames)
    for (const auto& p : f.position) {
      lo = lo.cwiseMin(p.cast<double>());
      hi = hi.cwiseMax(p.cast<double>());
    }
  auto header = gv::geometry_video_quantisation(lo, hi, paper, path);
  header.size = frames[0].size;
  header.level = frames[0].level();
  header.frames = static_cast<int>(frames.size());

  auto start = Clock::now();
  {
    gv::GeometryVideoWriter writer(path, header);
    for (const auto& f : frames) writer.add(f, "frame");
    writer.finish();
  }
  double encode = seconds_since(start);

  start = Clock::now();
  gv::GeometryVideoReader reader(path);
  gv::GeometryImage image;
  int decoded = 0;
  while (reader.read(image)) ++decoded;
  double decode = seconds_since(start);

  std::string mode = paper ? "paper 8-bit" : "16-bit";
  std::string size = std::to_string(header.size) + "²";
  double n = static_cast<double>(frames.size());
  std::printf("geometry video encode, %s, %s\t%.1f\tframes/s\n", mode.c_str(), size.c_str(), n / encode);
  std::printf("geometry video decode (with normals), %s, %s\t%.1f\tframes/s\n", mode.c_str(), size.c_str(),
              decoded / decode);
  std::printf("geometry video size, %s, %s\t%.0f\tbytes/frame\n", mode.c_str(), size.c_str(),
              static_cast<double>(std::filesystem::file_size(path)) / n);
  std::filesystem::remove(path);
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: geometry_video_bench FRAME.exr...\n";
    return 2;
  }
  try {
    std::vector<gv::GeometryImage> frames;
    for (int i = 1; i < argc; ++i) frames.push_back(gv::read_geometry_image(argv[i]));
    auto base = std::filesystem::temp_directory_path() / ("gv-bench-" + std::to_string(::getpid()));
    run(frames, false, base.string() + "-16.avi");
    run(frames, true, base.string() + "-paper.avi");
  } catch (const std::exception& e) {
    std::cerr << "geometry_video_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
