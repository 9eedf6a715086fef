// blend_seams GRAPH.json [RIG.yaml [REFERENCE.json]]: the seam figure of a motion graph
// (tools/gv-blend/seam.h), one row per crossing (its change over the clip's own motion around it, measured
// on REFERENCE's frames when given) and the worst and median ratios.
#include "libshared/error.h"
#include "tools/gv-blend/seam.h"

#include <algorithm>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: blend_seams GRAPH.json [cameras.yaml|\"\" [REFERENCE.json]]\n");
    return 2;
  }
  try {
    auto crossings = gv::blend::measure_seams(argv[1], argc > 2 ? argv[2] : "", argc > 3 ? argv[3] : "");
    std::vector<double> ratios;
    for (const auto& c : crossings) {
      std::printf("%s\t%.3f\tratio (change %.1f mm, motion %.1f mm)\n", c.name.c_str(), c.ratio(), c.change * 1000, c.motion * 1000);
      ratios.push_back(c.ratio());
    }
    std::sort(ratios.begin(), ratios.end());
    std::printf("worst\t%.3f\tratio\nmedian\t%.3f\tratio\n", ratios.empty() ? 0 : ratios.back(),
                ratios.empty() ? 0 : ratios[ratios.size() / 2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "blend_seams: %s\n", e.what());
    return 1;
  }
}
