#include "tools/gv-sphmap/repair.h"

#include <vector>

namespace gv::sphmap {
namespace {

// Face-connected components: the number of components and, per face, which one it belongs to.
int face_components(const Mesh& mesh, std::vector<int>& component) {
  component.assign(mesh.n_faces(), -1);
  int n = 0;
  std::vector<Mesh::FaceHandle> stack;
  for (auto seed : mesh.faces()) {
    if (component[seed.idx()] >= 0) continue;
    component[seed.idx()] = n;
    stack.push_back(seed);
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (auto v : mesh.fv_range(f))
        for (auto g : mesh.vf_range(v))
          if (component[g.idx()] < 0) {
            component[g.idx()] = n;
            stack.push_back(g);
          }
    }
    ++n;
  }
  return n;
}

std::string keep_largest_component(Mesh& mesh) {
  std::vector<int> component;
  int n = face_components(mesh, component);
  if (n <= 1) return "";
  std::vector<long> size(n, 0);
  for (int c : component) ++size[c];
  int largest = 0;
  for (int c = 1; c < n; ++c)
    if (size[c] > size[largest]) largest = c;
  long dropped = 0;
  for (auto f : mesh.faces())
    if (component[f.idx()] != largest) {
      mesh.delete_face(f, true);
      ++dropped;
    }
  mesh.garbage_collection();
  return "dropped " + std::to_string(n - 1) + " of " + std::to_string(n) + " components (" +
         std::to_string(dropped) + " faces)";
}

std::string close_holes(Mesh& mesh, int max_hole) {
  std::vector<std::vector<Mesh::HalfedgeHandle>> holes;
  std::vector<bool> seen(mesh.n_halfedges(), false);
  long too_large = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    std::vector<Mesh::HalfedgeHandle> loop;
    for (auto g = h; !seen[g.idx()]; g = mesh.next_halfedge_handle(g)) {
      seen[g.idx()] = true;
      loop.push_back(g);
    }
    if (static_cast<int>(loop.size()) <= max_hole) holes.push_back(loop);
    else ++too_large;
  }
  for (auto& loop : holes) {
    Mesh::Point centroid(0, 0, 0);
    for (auto h : loop) centroid += mesh.point(mesh.from_vertex_handle(h));
    auto c = mesh.add_vertex(centroid / static_cast<double>(loop.size()));
    // A boundary halfedge a → b has no face; the face a, b, c takes it with the mesh's orientation.
    for (auto h : loop) mesh.add_face(mesh.from_vertex_handle(h), mesh.to_vertex_handle(h), c);
  }
  std::string out;
  if (!holes.empty()) out = "closed " + std::to_string(holes.size()) + " hole" + (holes.size() == 1 ? "" : "s");
  if (too_large > 0)
    out += (out.empty() ? "" : ", ") + std::string("left ") + std::to_string(too_large) +
           " hole(s) larger than " + std::to_string(max_hole) + " edges open";
  return out;
}

} // namespace

std::string repair_mesh(Mesh& mesh, int max_hole) {
  std::string components = keep_largest_component(mesh);
  std::string holes = close_holes(mesh, max_hole);
  if (!holes.empty()) {
    mesh.update_normals();
  }
  if (components.empty()) return holes;
  return holes.empty() ? components : components + ", " + holes;
}

} // namespace gv::sphmap
