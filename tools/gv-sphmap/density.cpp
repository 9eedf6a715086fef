#include "tools/gv-sphmap/density.h"

#include "libshared/parallel_for.h"
#include "libshared/spherical_area.h"
#include "libshared/spherical_positive.h"
#include "tools/gv-sphmap/vertex_rings.h"

#include <atomic>
#include <cmath>

namespace gv::sphmap {

std::vector<double> sampling_density(const std::vector<Triangle>& faces, const std::vector<Vec3>& sphere) {
  std::vector<double> area(sphere.size(), 0.0), valence(sphere.size(), 0.0), density(sphere.size(), 0.0);
  for (auto& t : faces) {
    double a = spherical_area(sphere[t[0]], sphere[t[1]], sphere[t[2]]);
    for (int v : t) {
      area[v] += a;
      valence[v] += 1;
    }
  }
  for (std::size_t v = 0; v < sphere.size(); ++v)
    if (area[v] > 0) density[v] = valence[v] / area[v];
  return density;
}

int optimise_density(const std::vector<Triangle>& faces, std::vector<Vec3>& sphere,
                     const DensityOptions& options) {
  const std::size_t n = sphere.size();
  VertexRings inc = vertex_rings(faces, n);
  std::vector<double> face_area(faces.size()), weight(n, 0.0);
  int sweep = 0;
  while (sweep < options.sweeps) {
    ++sweep;
    // D0 / D(s_i') = Area / N_i': neighbours in sparse regions pull harder, spreading vertices evenly.
    parallel_for(faces.size(), [&](std::size_t f) {
      auto& t = faces[f];
      face_area[f] = spherical_area(sphere[t[0]], sphere[t[1]], sphere[t[2]]);
    });
    parallel_for(n, [&](std::size_t v) {
      double a = 0;
      for (int k = inc.offset[v]; k < inc.offset[v + 1]; ++k) a += face_area[inc.incident[k]];
      int valence = inc.offset[v + 1] - inc.offset[v];
      weight[v] = valence > 0 ? a / valence : 0.0;
    });
    std::atomic<long> moved_far{0};
    for (auto& cls : inc.colours) {
      parallel_for(cls.size(), [&](std::size_t i) {
        int v = cls[i];
        Vec3 mean(0, 0, 0);
        double total = 0;
        for (int k = inc.offset[v]; k < inc.offset[v + 1]; ++k) {
          int u = opposite(faces[inc.incident[k]], v).first;
          mean += weight[u] * sphere[u];
          total += weight[u];
        }
        if (!(total > 0)) return;
        Vec3 target = mean / total;
        const Vec3 s = sphere[v];
        for (double step = 0.5; step > 1.0 / 128; step *= 0.5) {
          Vec3 p = (s + step * (target - s)).normalized();
          bool inside = true;
          for (int k = inc.offset[v]; k < inc.offset[v + 1] && inside; ++k) {
            auto [a, b] = opposite(faces[inc.incident[k]], v);
            inside = spherical_positive(p, sphere[a], sphere[b]);
          }
          if (inside) {
            if ((p - s).norm() > options.epsilon) moved_far.fetch_add(1, std::memory_order_relaxed);
            sphere[v] = p;
            break;
          }
        }
      });
    }
    if (moved_far.load() == 0) break;
  }
  return sweep;
}

} // namespace gv::sphmap
