// match_error MATCHED.exr TARGET.exr: the correspondence error of a match, pixel by pixel the distance
// between the material coordinates the matched source carries (M.X M.Y M.Z) and the target's, in mm:
// "mean median p95 max count" on one line. Pixels of either image that lie more than 2 cm from their
// truth (M.distance, the hull's phantoms of a reconstructed surface) are left out and counted apart.
#include "formats/geometry_image.h"
#include "libshared/error.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: match_error MATCHED.exr TARGET.exr\n";
    return 2;
  }
  try {
    const auto matched = gv::read_geometry_image(argv[1]), target = gv::read_geometry_image(argv[2]);
    const auto a = gv::vector_channels(matched, "M"), b = gv::vector_channels(target, "M");
    if (a.empty()) throw gv::Error(argv[1], "no material coordinates (M.X M.Y M.Z)");
    if (b.empty()) throw gv::Error(argv[2], "no material coordinates (M.X M.Y M.Z)");
    if (a.size() != b.size()) throw gv::Error(argv[1], "not the target's size");
    auto far = [](const gv::GeometryImage& g, std::size_t i) {
      auto d = g.channels.find("M.distance");
      return d != g.channels.end() && d->second[i] > 0.02f;
    };
    std::vector<double> error;
    long phantoms = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (far(matched, i) || far(target, i)) {
        ++phantoms;
        continue;
      }
      error.push_back(1000.0 * (a[i] - b[i]).cast<double>().norm());
    }
    std::sort(error.begin(), error.end());
    double sum = 0;
    for (double e : error) sum += e;
    auto at = [&](double q) { return error.empty() ? 0.0 : error[static_cast<std::size_t>(q * double(error.size() - 1))]; };
    std::printf("%.3f %.3f %.3f %.3f %zu %ld\n", error.empty() ? 0.0 : sum / double(error.size()), at(0.5), at(0.95),
                error.empty() ? 0.0 : error.back(), error.size(), phantoms);
  } catch (const gv::Error& e) {
    std::cerr << "match_error: " << e.file() << ": " << e.reason() << "\n";
    return 1;
  }
  return 0;
}
