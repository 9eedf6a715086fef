#include "libshared/geometry_image_match.h"

#include "libshared/canonical_directions.h"
#include "libshared/error.h"
#include "libshared/octahedral.h"
#include "libshared/octahedral_grid.h"
#include "libshared/octahedral_representative.h"
#include "libshared/parallel_for.h"
#include "libshared/sphere_locator.h"
#include "libshared/stats.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <sstream>

namespace gv::match {
namespace {



bool valid_size(int N) {
  if (N == 255) return true;
  for (int k = 2; k <= 12; ++k)
    if (N == (1 << k) + 1) return true;
  return false;
}

// A fractional pixel (y, x) of an N×N image as three pixels and their weights: linear in the triangle
// of the file's triangulation (octahedral_triangles) that holds it, so that border points stay on the
// border and the quadrants' diagonals stay where they are.
struct LayoutPoint {
  std::array<int, 3> pixel;
  Eigen::Vector3d weight;
};

LayoutPoint layout_point(int N, double y, double x) {
  const int half = (N - 1) / 2;
  const int r0 = std::min(static_cast<int>(y), N - 2), c0 = std::min(static_cast<int>(x), N - 2);
  const double fy = y - r0, fx = x - c0;
  const int a = r0 * N + c0, b = a + 1, d = a + N, e = d + 1;
  if ((r0 >= half) == (c0 >= half)) // split along b–d
    return fx + fy <= 1 ? LayoutPoint{{a, b, d}, {1 - fx - fy, fx, fy}} : LayoutPoint{{e, d, b}, {fx + fy - 1, 1 - fx, 1 - fy}};
  return fx >= fy ? LayoutPoint{{a, b, e}, {1 - fx, fx - fy, fy}} : LayoutPoint{{a, e, d}, {1 - fy, fx, fy - fx}};
}

// Pixel p of an n×n image as a point of an N×N one (the same unfolding at another size).
LayoutPoint layout_point(int N, int n, int p) {
  const double scale = static_cast<double>(N - 1) / (n - 1);
  return layout_point(N, (p / n) * scale, (p % n) * scale);
}

template <class T> T blend(const std::vector<T>& values, const LayoutPoint& at) {
  return at.weight[0] * values[static_cast<std::size_t>(at.pixel[0])] +
         at.weight[1] * values[static_cast<std::size_t>(at.pixel[1])] +
         at.weight[2] * values[static_cast<std::size_t>(at.pixel[2])];
}

std::vector<Eigen::Vector3d> as_double(const std::vector<Eigen::Vector3f>& v) {
  std::vector<Eigen::Vector3d> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i].cast<double>();
  return out;
}

// The image's attributes at each vertex of the M×M grid: its own pixels when it is M×M, else linear in
// its own triangulation.
struct Resampled {
  SurfaceSamples samples;
  std::map<std::string, std::vector<double>> channels;
};

Resampled resample_to(const GeometryImage& image, const OctahedralGrid& grid) {
  const int N = image.size, M = grid.N;
  const auto P = as_double(image.position), Nn = as_double(image.normal), C = as_double(image.colour);
  Resampled out;
  const auto V = static_cast<std::size_t>(grid.vertices());
  out.samples.position.resize(V);
  if (!Nn.empty()) out.samples.normal.resize(V);
  if (!C.empty()) out.samples.colour.resize(V);
  for (const auto& [name, values] : image.channels)
    if (name.rfind("S.", 0) != 0) out.channels[name].resize(V);
  for (std::size_t v = 0; v < V; ++v) {
    const LayoutPoint at = layout_point(N, M, grid.pixel[v]);
    out.samples.position[v] = blend(P, at);
    if (!Nn.empty()) out.samples.normal[v] = blend(Nn, at).normalized();
    if (!C.empty()) out.samples.colour[v] = blend(C, at);
    for (auto& [name, values] : out.channels) {
      const auto& in = image.channels.at(name);
      values[v] = at.weight[0] * in[static_cast<std::size_t>(at.pixel[0])] + at.weight[1] * in[static_cast<std::size_t>(at.pixel[1])] +
                  at.weight[2] * in[static_cast<std::size_t>(at.pixel[2])];
    }
  }
  return out;
}

// The canonical direction of every vertex of an n×n grid, from the M×M grid's canonical directions.
std::vector<Eigen::Vector3d> canonical_at(const OctahedralGrid& grid, const OctahedralGrid& top,
                                          const std::vector<Eigen::Vector3d>& canonical) {
  std::vector<Eigen::Vector3d> at_pixel(static_cast<std::size_t>(top.N) * top.N);
  for (std::size_t p = 0; p < at_pixel.size(); ++p) at_pixel[p] = canonical[static_cast<std::size_t>(top.vertex_of[p])];
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(grid.vertices()));
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = blend(at_pixel, layout_point(top.N, grid.N, grid.pixel[v])).normalized();
  return out;
}

void check_image(const GeometryImage& g, const std::string& path) {
  const int N = g.size;
  if (!valid_size(N)) throw Error(path, "size " + std::to_string(N) + ": gv-match takes 2^k+1 (5 ... 4097) or 255");
  auto finite = [&](const std::vector<Eigen::Vector3f>& v, const char* what) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!v[i].allFinite())
        throw Error(path, std::string(what) + " at row " + std::to_string(i / N) + ", column " + std::to_string(i % N) + " is not finite");
  };
  finite(g.normal, "normal");
  finite(g.colour, "colour");
  for (const auto& [name, values] : g.channels)
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        throw Error(path, "channel " + name + " at row " + std::to_string(i / N) + ", column " + std::to_string(i % N) + " is not finite");
  Eigen::AlignedBox3f box;
  for (const auto& p : g.position) box.extend(p);
  const float tolerance = 1e-5f * std::max(box.diagonal().norm(), 1e-30f);
  long broken = 0;
  int first = -1;
  for (int i = 0; i < N * N; ++i) {
    const int r = octahedral_representative(i, N);
    if ((g.position[static_cast<std::size_t>(i)] - g.position[static_cast<std::size_t>(r)]).norm() > tolerance) {
      if (first < 0) first = i;
      ++broken;
    }
  }
  if (broken > 0)
    throw Error(path, "the seams do not hold: " + std::to_string(broken) + " border pixels differ from the pixel they fold onto (first at row " +
                          std::to_string(first / N) + ", column " + std::to_string(first % N) + ")");
  double volume = 0;
  for (const auto& t : octahedral_triangles(N)) {
    const Eigen::Vector3d a = g.position[static_cast<std::size_t>(t[0])].cast<double>(),
                          b = g.position[static_cast<std::size_t>(t[1])].cast<double>(),
                          c = g.position[static_cast<std::size_t>(t[2])].cast<double>();
    volume += a.dot(b.cross(c)) / 6;
  }
  if (!(volume > 0))
    throw Error(path, "inside-out surface (signed volume " + (std::ostringstream() << volume).str() +
                          "): it would be matched as a mirror image");
}

// The source's deformed sphere inverted at its own canonical directions: where `init`'s correspondence
// (target vertex j → a point of the source's sphere) puts each source vertex among the target's vertices.
std::vector<Eigen::Vector3d> invert_correspondence(const GeometryImage& init, const std::string& path,
                                                   const OctahedralGrid& top, const std::vector<Eigen::Vector3d>& canonical) {
  const auto S = vector_channels(init, "S");
  if (S.empty()) throw Error(path, "no correspondence channels (S.X S.Y S.Z): not made by gv-match");
  const OctahedralGrid grid = octahedral_grid(init.size);
  const auto target_canonical = canonical_at(grid, top, canonical);
  std::vector<Eigen::Vector3d> from(static_cast<std::size_t>(grid.vertices()));
  for (std::size_t v = 0; v < from.size(); ++v) {
    from[v] = S[static_cast<std::size_t>(grid.pixel[v])].cast<double>();
    if (!(std::abs(from[v].norm() - 1) < 1e-3)) throw Error(path, "its correspondence holds a point off the unit sphere");
    from[v].normalize();
  }
  SphereLocator locator(from, grid.triangles);
  std::vector<Eigen::Vector3d> s(canonical.size());
  parallel_for(s.size(), [&](std::size_t v) {
    const auto hit = locator.locate(canonical[v]);
    const auto& t = grid.triangles[static_cast<std::size_t>(hit.face)];
    s[v] = (hit.weights[0] * target_canonical[static_cast<std::size_t>(t[0])] + hit.weights[1] * target_canonical[static_cast<std::size_t>(t[1])] +
            hit.weights[2] * target_canonical[static_cast<std::size_t>(t[2])]).normalized();
  });
  // The correspondence is sampled at the target's pixels, so where the match squeezed the source hard its
  // inverse can fold a few triangles: their corners are moved to their rings' means until none is folded.
  for (int pass = 0; pass < 100 && inverted_triangles(s, top.N) > 0; ++pass)
    for (const auto& t : top.triangles) {
      if (s[static_cast<std::size_t>(t[0])].dot(s[static_cast<std::size_t>(t[1])].cross(s[static_cast<std::size_t>(t[2])])) > 0) continue;
      for (int v : t) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int k = top.ring_start[static_cast<std::size_t>(v)]; k < top.ring_start[static_cast<std::size_t>(v) + 1]; ++k)
          mean += s[static_cast<std::size_t>(top.ring[static_cast<std::size_t>(k)])];
        s[static_cast<std::size_t>(v)] = mean.normalized();
      }
    }
  if (long inverted = inverted_triangles(s, top.N); inverted > 0)
    throw Error(path, "its correspondence, inverted, folds " + std::to_string(inverted) + " triangles");
  return s;
}

std::string numbers(std::initializer_list<double> values) {
  std::ostringstream out;
  out << std::setprecision(9);
  bool first = true;
  for (double v : values) out << (first ? "" : " ") << v, first = false;
  return out.str();
}

} // namespace

std::string fingerprint(const GeometryImage& image) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& p : image.position)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t bits;
      std::memcpy(&bits, &p[k], sizeof bits);
      for (int b = 0; b < 4; ++b) h = (h ^ ((bits >> (8 * b)) & 0xff)) * 1099511628211ull;
    }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << h;
  return out.str();
}

GeometryImage match_images(const NamedImage& source, const NamedImage& target, const MatchOptions& options,
                           MatchReport& report, const NamedImage* init) {
  check_image(source.image, source.path);
  check_image(target.image, target.path);
  if (source.image.units != target.image.units)
    throw Error(source.path, "units \"" + source.image.units + "\", the target's \"" + target.image.units + "\"");
  const int M = source.image.size == 255 || target.image.size == 255 ? 257 : std::max(source.image.size, target.image.size);
  const OctahedralGrid top = octahedral_grid(M);
  const auto canonical = canonical_directions(M);
  std::vector<Eigen::Vector3d> start;
  if (init) {
    auto known = init->image.attributes.find("match:target");
    if (known == init->image.attributes.end()) throw Error(init->path, "not a match (no gv:match:target attribute)");
    if (known->second != fingerprint(target.image) || init->image.size != target.image.size)
      throw Error(init->path, "a match onto another target than " + target.path);
    start = invert_correspondence(init->image, init->path, top, canonical);
  }

  Timer prepare("resample");
  const Resampled from = resample_to(source.image, top), onto = resample_to(target.image, top);
  prepare.stop();
  const auto s = match_spheres(from.samples, onto.samples, M, options, report, init ? &start : nullptr);

  // Every pixel of the target at its canonical direction, located in the deformed source.
  Timer timer("output");
  const int N = target.image.size;
  const OctahedralGrid out_grid = octahedral_grid(N);
  const auto direction = canonical_at(out_grid, top, canonical);
  SphereLocator locator(s, top.triangles);
  const auto V = static_cast<std::size_t>(out_grid.vertices());
  std::vector<std::array<int, 3>> corner(V);
  std::vector<Eigen::Vector3d> weight(V);
  parallel_for(V, [&](std::size_t v) {
    const auto hit = locator.locate(direction[v]);
    corner[v] = top.triangles[static_cast<std::size_t>(hit.face)];
    weight[v] = hit.weights;
  });
  auto at = [&](const std::vector<Eigen::Vector3d>& values, std::size_t v) {
    return Eigen::Vector3d(weight[v][0] * values[static_cast<std::size_t>(corner[v][0])] +
                           weight[v][1] * values[static_cast<std::size_t>(corner[v][1])] +
                           weight[v][2] * values[static_cast<std::size_t>(corner[v][2])]);
  };
  GeometryImage matched;
  matched.size = N;
  matched.units = target.image.units;
  const std::size_t pixels = static_cast<std::size_t>(N) * N;
  matched.position.resize(pixels);
  if (!from.samples.normal.empty()) matched.normal.resize(pixels);
  if (!from.samples.colour.empty()) matched.colour.resize(pixels);
  std::vector<Eigen::Vector3f> came_from(pixels);
  for (const auto& [name, values] : from.channels) matched.channels[name].resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    const auto v = static_cast<std::size_t>(out_grid.vertex_of[p]);
    matched.position[p] = at(from.samples.position, v).cast<float>();
    if (!matched.normal.empty()) matched.normal[p] = at(from.samples.normal, v).normalized().cast<float>();
    if (!matched.colour.empty()) matched.colour[p] = at(from.samples.colour, v).cast<float>();
    came_from[p] = at(canonical, v).normalized().cast<float>();
    for (auto& [name, values] : matched.channels) {
      const auto& in = from.channels.at(name);
      values[p] = static_cast<float>(weight[v][0] * in[static_cast<std::size_t>(corner[v][0])] +
                                     weight[v][1] * in[static_cast<std::size_t>(corner[v][1])] +
                                     weight[v][2] * in[static_cast<std::size_t>(corner[v][2])]);
    }
  }
  set_vector_channels(matched, "S", came_from);
  const Eigen::Matrix3d& R = report.rotation;
  matched.attributes["match:rotation"] = numbers({R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
  matched.attributes["match:yaw"] = numbers({report.yaw * 180 / M_PI});
  matched.attributes["match:energy"] = numbers({report.energy});
  std::string iterations;
  for (const auto& l : report.levels) iterations += (iterations.empty() ? "" : " ") + std::to_string(l.iterations);
  matched.attributes["match:iterations"] = iterations;
  matched.attributes["match:flips"] = std::to_string(report.flips);
  matched.attributes["match:source"] = fingerprint(source.image);
  matched.attributes["match:target"] = fingerprint(target.image);
  return matched;
}

} // namespace gv::match
