// gv-testgen diff ...: inputs for gv-diff whose distances are known in advance.
//   cube OUT.ply HALF N        an axis-aligned cube of half-size HALF about the origin, each side an N×N
//                              grid of squares cut into two triangles: the distance between two such cubes
//                              is exact (HALF₂ − HALF₁ one way, √3 times that the other, at the corners)
//   offset IN OUT.ply D        every vertex moved by D along its normal (the mesh's own, or computed)
//   gim-offset IN OUT.exr G D  D added to the first channel of group G (P, N or RGB) of every pixel
//   video OUT.avi IN.exr...    the images as a geometry video, quantised to 16 bits over their box
#include "tests/testgen/testgen.h"

#include "formats/geometry_video.h"
#include "formats/mesh.h"

#include <stdexcept>

namespace gv::testgen {
namespace {

using Vec = OpenMesh::Vec3d;

constexpr const char* kUsage =
    "cube OUT.ply HALF N | offset IN OUT.ply D | gim-offset IN OUT.exr P|N|RGB D | video OUT.avi IN.exr...";

Mesh cube(double half, int n) {
  Mesh mesh;
  // Each side: its outward axis and two in-plane axes ordered so that (u × v) points outwards.
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Vec normal(0, 0, 0), u(0, 0, 0), v(0, 0, 0);
      normal[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = sign;
      std::vector<Mesh::VertexHandle> grid;
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          double s = -1 + 2.0 * i / n, t = -1 + 2.0 * j / n;
          grid.push_back(mesh.add_vertex(half * (normal + s * u + t * v)));
        }
      auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j * (n + 1) + i)]; };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
          mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
  mesh.update_normals();
  return mesh;
}

void gim_offset(const std::string& in, const std::string& out, const std::string& group, double d) {
  GeometryImage image = read_geometry_image(in);
  auto& values = group == "P" ? image.position : group == "N" ? image.normal : image.colour;
  if (group != "P" && group != "N" && group != "RGB") throw std::runtime_error("gim-offset: group P, N or RGB");
  for (auto& v : values) v[0] += static_cast<float>(d);
  write_geometry_image(image, out);
}

void video(const std::string& out, const std::vector<std::string>& frames) {
  std::vector<GeometryImage> images;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& f : frames) {
    images.push_back(read_geometry_image(f));
    for (const auto& p : images.back().position) {
      lo = lo.cwiseMin(p.cast<double>());
      hi = hi.cwiseMax(p.cast<double>());
    }
  }
  GeometryVideoHeader header = geometry_video_quantisation(lo, hi, false, out);
  header.size = images.front().size;
  header.level = images.front().level();
  header.frames = static_cast<int>(images.size());
  header.colour = !images.front().colour.empty();
  GeometryVideoWriter writer(out, header);
  for (std::size_t i = 0; i < images.size(); ++i) writer.add(images[i], frames[i]);
  writer.finish();
}

int run(const std::vector<std::string>& args) {
  if (args.size() == 4 && args[0] == "cube") {
    int n = std::stoi(args[3]);
    if (n < 1 || n > 100) throw std::runtime_error("cube: N must be 1..100");
    write_mesh(cube(std::stod(args[2]), n), args[1], false);
  } else if (args.size() == 4 && args[0] == "offset") {
    MeshContents contents;
    Mesh mesh = read_mesh(args[1], &contents);
    if (!contents.normals) mesh.update_normals();
    double d = std::stod(args[3]);
    for (auto v : mesh.vertices()) mesh.set_point(v, mesh.point(v) + d * mesh.normal(v));
    write_mesh(mesh, args[2], contents.colours);
  } else if (args.size() == 5 && args[0] == "gim-offset") {
    gim_offset(args[1], args[2], args[3], std::stod(args[4]));
  } else if (args.size() >= 3 && args[0] == "video") {
    video(args[1], std::vector<std::string>(args.begin() + 2, args.end()));
  } else {
    throw std::runtime_error("usage: gv-testgen diff " + std::string(kUsage));
  }
  return 0;
}

GV_TESTGEN("diff", kUsage, run);

} // namespace
} // namespace gv::testgen
