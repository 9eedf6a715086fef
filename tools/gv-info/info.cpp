#include "tools/gv-info/info.h"

#include "formats/file_kind.h"
#include "formats/geometry_image.h"
#include "formats/geometry_video.h"
#include "formats/mesh.h"
#include "formats/motion_graph.h"
#include "formats/rig.h"
#include "formats/volume.h"
#include "libshared/error.h"
#include "libshared/mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace gv {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// Booleans stay JSON booleans; the text form says yes or no.
bool yes_no(bool b) { return b; }

template <class V> Json triple(const V& v) { return Json::array({v[0], v[1], v[2]}); }

FileKind kind_of(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path, "no such file");
  if (fs::is_directory(path, ec)) throw Error(path, "is a directory");
  char head[16] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(head, sizeof head);
  auto n = static_cast<std::size_t>(in.gcount());
  if (n == 0) throw Error(path, "empty file");
  FileKind kind = file_kind(std::string_view(head, n));
  // A PNG or another RIFF file is none of gv's, whatever its name says; the name decides only where the
  // bytes say nothing.
  if (kind == FileKind::unknown || kind == FileKind::png || kind == FileKind::riff) kind = file_kind_of_name(path);
  return kind;
}

Json describe_rig(const std::string& path) {
  Rig rig = read_rig(path);
  Json d = {{"kind", "rig"}, {"cameras", rig.cameras.size()}, {"units", rig.units}, {"up", triple(rig.up)},
            {"floor", rig.floor}};
  Json cameras = Json::object();
  for (auto& c : rig.cameras)
    cameras[c.name] = {{"size", Json::array({c.width, c.height})},
                       {"focal", Json::array({c.K(0, 0), c.K(1, 1)})},
                       {"centre", Json::array({c.K(0, 2), c.K(1, 2)})},
                       {"distortion", yes_no(c.has_distortion())}};
  d["camera"] = cameras;
  return d;
}

double triangle_area(const OpenMesh::Vec3d& a, const OpenMesh::Vec3d& b, const OpenMesh::Vec3d& c) {
  return 0.5 * OpenMesh::cross(b - a, c - a).norm();
}

Json describe_mesh(const std::string& path) {
  MeshArrays mesh = read_raw_mesh(path);
  auto point = [&](Eigen::Index v) { return OpenMesh::Vec3d(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)); };
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::toupper(c); });
  Json d = {{"kind", "mesh"}, {"format", ext == ".OBJ" || ext == ".OFF" ? ext.substr(1) : "PLY"}};
  MeshTopology t = mesh_topology(mesh);
  d["vertices"] = t.vertices;
  d["faces"] = t.faces;
  d["edges"] = t.edges;
  if (mesh.V.rows() > 0) {
    OpenMesh::Vec3d lo = point(0), hi = point(0);
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
      lo.minimize(point(v));
      hi.maximize(point(v));
    }
    d["bounds"] = {{"min", triple(lo)}, {"max", triple(hi)}};
  }
  MeshContents c = mesh_contents(mesh);
  d["normals"] = yes_no(c.normals);
  d["colours"] = yes_no(c.colours);
  d["sphere"] = yes_no(c.sphere);
  d["material"] = yes_no(c.material);
  d["manifold"] = yes_no(t.manifold());
  d["non_manifold_edges"] = t.non_manifold_edges;
  d["non_manifold_vertices"] = t.non_manifold_vertices;
  d["closed"] = yes_no(t.closed());
  d["boundary_loops"] = t.boundary_loops;
  d["components"] = t.components;
  d["isolated_vertices"] = t.isolated_vertices;
  d["euler"] = t.euler;
  // The genus formula only means something on a manifold surface.
  if (t.manifold()) d["genus"] = t.genus;
  else d["genus"] = "undefined (not manifold)";
  if (mesh.F.rows() > 0) {
    double smallest = std::numeric_limits<double>::infinity();
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      smallest = std::min(smallest, triangle_area(point(mesh.F(f, 0)), point(mesh.F(f, 1)), point(mesh.F(f, 2))));
    d["smallest_face_area"] = smallest;
  }
  return d;
}

Json describe_volume(const std::string& path) {
  VolumeSummary v = summarize_volume(path);
  Json d = {{"kind", "volume"}, {"grids", v.grids.size()}};
  if (!v.provenance.empty()) d["provenance"] = v.provenance;
  Json grids = Json::object();
  for (auto& g : v.grids) {
    Json grid = {{"type", g.type}, {"voxel_size", triple(g.voxel_size)}, {"active_voxels", g.active_voxels}};
    if (!g.empty) grid["bounds"] = {{"min", triple(g.world_min)}, {"max", triple(g.world_max)}};
    grids[g.name] = grid;
  }
  d["grid"] = grids;
  return d;
}

// The octahedral unfolding repeats its border mirrored (libshared/octahedral.h): the largest distance
// between a border pixel and its twin says whether the seams hold.
double seam_error(const GeometryImage& image) {
  int n = image.size;
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    worst = std::max<double>(worst, (image.P(0, k) - image.P(0, n - 1 - k)).norm());
    worst = std::max<double>(worst, (image.P(n - 1, k) - image.P(n - 1, n - 1 - k)).norm());
    worst = std::max<double>(worst, (image.P(k, 0) - image.P(n - 1 - k, 0)).norm());
    worst = std::max<double>(worst, (image.P(k, n - 1) - image.P(n - 1 - k, n - 1)).norm());
  }
  return worst;
}

Json describe_geometry_image(const std::string& path) {
  GeometryImage image = read_geometry_image(path);
  Json d = {{"kind", "geometry image"}, {"size", image.size}, {"level", image.level()}, {"units", image.units}};
  std::string channels = "P.X P.Y P.Z";
  if (!image.normal.empty()) channels += " N.X N.Y N.Z";
  if (!image.colour.empty()) channels += " R G B";
  d["channels"] = channels;
  if (!image.position.empty()) {
    Eigen::Vector3f lo = image.position[0], hi = image.position[0];
    for (auto& p : image.position) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    d["bounds"] = {{"min", triple(lo)}, {"max", triple(hi)}};
    double error = seam_error(image);
    d["seams"] = error <= 1e-5 ? "hold" : "do not hold";
    d["seam_error"] = error;
  }
  return d;
}

Json describe_geometry_video(const std::string& path) {
  GeometryVideoHeader h = read_geometry_video_header(path);
  Json d = {{"kind", "geometry video"}, {"frames", h.frames}, {"fps", h.fps}, {"size", h.size},
            {"level", h.level}, {"bits", h.bits}, {"units", h.units}, {"origin", triple(h.origin)},
            {"step_mm", triple(h.step * 1000.0)}, {"colour", yes_no(h.colour)}};
  std::error_code ec;
  auto bytes = fs::file_size(path, ec);
  if (!ec && h.frames > 0) d["bytes_per_frame"] = static_cast<double>(bytes) / h.frames;
  if (!h.provenance.empty()) d["provenance"] = h.provenance;
  return d;
}

Json describe_motion_graph(const std::string& path) {
  MotionGraph g = read_motion_graph(path);
  Json d = {{"kind", "motion graph"}, {"fps", g.fps}, {"clips", g.clips.size()},
            {"transitions", g.transitions.size()}};
  Json clips = Json::object();
  for (auto& c : g.clips)
    clips[c.name] = {{"video", c.video}, {"frames", c.frames}, {"cyclic", yes_no(c.cyclic)}};
  d["clip"] = clips;
  Json transitions = Json::object();
  for (auto& t : g.transitions)
    transitions[t.name] = {{"video", t.video}, {"frames", t.frames}, {"from", t.from}, {"to", t.to}};
  d["transition"] = transitions;
  if (!g.provenance.empty()) d["provenance"] = g.provenance;
  return d;
}

std::string scalar_text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v.get<double>());
    return text;
  }
  return v.dump();
}

void flatten(std::ostringstream& out, const std::string& key, const Json& v) {
  if (v.is_object()) {
    for (auto& [k, child] : v.items()) flatten(out, key.empty() ? k : key + "." + k, child);
    return;
  }
  out << "  " << key << ":";
  if (v.is_array())
    for (auto& item : v) out << " " << scalar_text(item);
  else
    out << " " << scalar_text(v);
  out << "\n";
}

} // namespace

Json describe_file(const std::string& path) {
  try {
    switch (kind_of(path)) {
    case FileKind::rig: return describe_rig(path);
    case FileKind::mesh: return describe_mesh(path);
    case FileKind::volume: return describe_volume(path);
    case FileKind::geometry_image: return describe_geometry_image(path);
    case FileKind::geometry_video: return describe_geometry_video(path);
    case FileKind::motion_graph: return describe_motion_graph(path);
    case FileKind::png:
    case FileKind::riff:
    case FileKind::unknown: break;
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path, e.what());
  }
  throw Error(path, "not a file gv-info knows (rig YAML, PLY/OBJ/OFF, VDB, EXR, AVI or motion-graph JSON)");
}

std::string info_text(const std::string& path, const Json& description) {
  std::ostringstream out;
  out << path << ":\n";
  flatten(out, "", description);
  return out.str();
}

} // namespace gv
