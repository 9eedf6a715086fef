#include "tools/gv-sphmap/progressive_mesh.h"

#include "libshared/error.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/ModRoundnessT.hh>

#include <string>

namespace gv::sphmap {
namespace {

// The input's numbers of the working copy's vertices and faces, which garbage collection between the
// two passes renumbers.
struct InputNumbers {
  OpenMesh::VPropHandleT<int> vertex;
  OpenMesh::FPropHandleT<int> face;
};

// A binary module that accepts every collapse and records, just before it happens, what undoing it needs.
template <class MeshT> class ModRecordT : public OpenMesh::Decimater::ModBaseT<MeshT> {
public:
  DECIMATING_MODULE(ModRecordT, MeshT, Record);
  explicit ModRecordT(MeshT& mesh) : Base(mesh, true) {}
  void set_output(ProgressiveMesh* pm, InputNumbers numbers) {
    pm_ = pm;
    numbers_ = numbers;
  }

  float collapse_priority(const CollapseInfo&) override { return Base::LEGAL_COLLAPSE; }

  void preprocess_collapse(const CollapseInfo& ci) override {
    const MeshT& m = Base::mesh();
    VertexSplit s;
    s.v0 = m.property(numbers_.vertex, ci.v0);
    s.v1 = m.property(numbers_.vertex, ci.v1);
    s.faces = {m.property(numbers_.face, ci.fl), m.property(numbers_.face, ci.fr)};
    for (int k = 0; k < 2; ++k) s.triangles[k] = triangle(m, k == 0 ? ci.fl : ci.fr, numbers_);
    s.first_moved = static_cast<int>(pm_->moved_faces.size());
    for (auto f : m.vf_range(ci.v0))
      if (f != ci.fl && f != ci.fr) pm_->moved_faces.push_back(m.property(numbers_.face, f));
    s.moved = static_cast<int>(pm_->moved_faces.size()) - s.first_moved;
    pm_->splits.push_back(s);
  }

  static Triangle triangle(const MeshT& m, typename MeshT::FaceHandle f, InputNumbers numbers) {
    Triangle t{};
    int k = 0;
    for (auto v : m.fv_range(f)) t[k++] = m.property(numbers.vertex, v);
    return t;
  }

private:
  ProgressiveMesh* pm_ = nullptr;
  InputNumbers numbers_;
};

using Decimater = OpenMesh::Decimater::DecimaterT<Mesh>;
using ModQuadric = OpenMesh::Decimater::ModQuadricT<Mesh>::Handle;
using ModNormalFlipping = OpenMesh::Decimater::ModNormalFlippingT<Mesh>::Handle;
using ModRoundness = OpenMesh::Decimater::ModRoundnessT<Mesh>::Handle;
using ModRecord = ModRecordT<Mesh>::Handle;

// One decimation pass down to four vertices; `careful` adds the geometric constraints that keep the
// coarse meshes good approximations (which keeps the map's distortion low), at the price of stopping
// early on awkward shapes.
void decimate(Mesh& work, ProgressiveMesh& pm, InputNumbers numbers, bool careful) {
  Decimater decimater(work);
  ModQuadric quadric;
  ModRecord record;
  ModNormalFlipping flipping;
  ModRoundness roundness;
  decimater.add(quadric);
  decimater.add(record);
  if (careful) {
    decimater.add(flipping);
    decimater.module(flipping).set_max_normal_deviation(60.0);
    decimater.add(roundness);
    decimater.module(roundness).set_binary(true);
    decimater.module(roundness).set_min_angle(5.0, true);
  }
  decimater.module(record).set_output(&pm, numbers);
  decimater.initialize();
  decimater.decimate_to(4);
}

} // namespace

ProgressiveMesh simplify_to_tetrahedron(const Mesh& mesh) {
  Mesh work = mesh;
  work.update_face_normals();
  InputNumbers numbers;
  work.add_property(numbers.vertex);
  work.add_property(numbers.face);
  for (auto v : work.vertices()) work.property(numbers.vertex, v) = v.idx();
  for (auto f : work.faces()) work.property(numbers.face, f) = f.idx();
  ProgressiveMesh pm;
  const std::size_t n = work.n_vertices();
  decimate(work, pm, numbers, true);
  if (n - pm.splits.size() > 4) {
    // The decimater's modules walk every face, deleted or not: compact the mesh before the second pass.
    work.garbage_collection();
    decimate(work, pm, numbers, false);
  }
  if (n - pm.splits.size() != 4)
    throw Error("", "simplification stopped at " + std::to_string(n - pm.splits.size()) +
                        " vertices instead of a tetrahedron");
  for (auto f : work.faces()) {
    if (work.status(f).deleted()) continue;
    pm.base_faces.push_back(work.property(numbers.face, f));
    pm.base_triangles.push_back(ModRecordT<Mesh>::triangle(work, f, numbers));
  }
  return pm;
}

} // namespace gv::sphmap
