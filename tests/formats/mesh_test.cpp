#include "formats/mesh.h"

#include "libshared/error.h"
#include "libshared/read_text.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace {


void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

void testgen(const std::string& args) {
  std::string command = std::string(GV_BINARY_DIR) + "/bin/gv-testgen mesh " + args;
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// A small mesh with awkward doubles, colours and both extra properties.
gv::Mesh quad_mesh() {
  gv::Mesh mesh;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<gv::Mesh::VertexHandle> v;
  for (int i = 0; i < 4; ++i) v.push_back(mesh.add_vertex(gv::Mesh::Point(u(random), u(random), u(random))));
  mesh.add_face(v[0], v[1], v[2]);
  mesh.add_face(v[0], v[2], v[3]);
  mesh.update_normals();
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> sphere, material;
  mesh.add_property(sphere, gv::kSphereProperty);
  mesh.add_property(material, gv::kMaterialProperty);
  for (auto h : mesh.vertices()) {
    mesh.set_color(h, gv::Mesh::Color(h.idx() * 60, 255 - h.idx(), 7));
    mesh.property(sphere, h) = OpenMesh::Vec3d(u(random), u(random), 1.0 / 3.0);
    mesh.property(material, h) = OpenMesh::Vec3d(0.1 * h.idx(), std::nextafter(1.0, 2.0), -0.0);
  }
  return mesh;
}

std::string error_of(const std::string& path) {
  try {
    gv::read_mesh(path);
  } catch (const gv::Error& e) {
    EXPECT_EQ(e.file(), path);
    return e.reason();
  }
  return "no error";
}

} // namespace

TEST(Mesh, RoundTripIsExact) {
  gv::test::ScratchFolder dir("mesh-test");
  gv::Mesh mesh = quad_mesh();
  gv::write_mesh(mesh, dir / "a.ply");
  gv::MeshContents contents;
  gv::Mesh back = gv::read_mesh(dir / "a.ply", &contents);
  EXPECT_TRUE(contents.normals && contents.colours && contents.sphere && contents.material);
  ASSERT_EQ(back.n_vertices(), mesh.n_vertices());
  ASSERT_EQ(back.n_faces(), mesh.n_faces());
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> s0, s1, m0, m1;
  ASSERT_TRUE(mesh.get_property_handle(s0, gv::kSphereProperty) && back.get_property_handle(s1, gv::kSphereProperty));
  ASSERT_TRUE(mesh.get_property_handle(m0, gv::kMaterialProperty) && back.get_property_handle(m1, gv::kMaterialProperty));
  for (auto v : mesh.vertices()) {
    auto w = gv::Mesh::VertexHandle(v.idx());
    EXPECT_EQ(back.point(w), mesh.point(v));
    EXPECT_EQ(back.normal(w), mesh.normal(v));
    EXPECT_EQ(back.color(w), mesh.color(v));
    EXPECT_EQ(back.property(s1, w), mesh.property(s0, v));
    EXPECT_EQ(back.property(m1, w), mesh.property(m0, v));
  }
  for (auto f : mesh.faces()) {
    std::vector<int> a, b;
    for (auto v : mesh.fv_ccw_range(f)) a.push_back(v.idx());
    for (auto v : back.fv_ccw_range(gv::Mesh::FaceHandle(f.idx()))) b.push_back(v.idx());
    EXPECT_EQ(a, b);
  }
  gv::write_mesh(back, dir / "b.ply");
  EXPECT_EQ(gv::read_text(dir / "a.ply"), gv::read_text(dir / "b.ply"));
}

TEST(Mesh, WithoutColoursOrProperties) {
  gv::test::ScratchFolder dir("mesh-test");
  gv::Mesh mesh;
  auto a = mesh.add_vertex({0, 0, 0}), b = mesh.add_vertex({1, 0, 0}), c = mesh.add_vertex({0, 1, 0});
  mesh.add_face(a, b, c);
  for (auto v : mesh.vertices()) mesh.set_normal(v, gv::Mesh::Normal(0, 0, 0));
  gv::write_mesh(mesh, dir / "t.ply", false);
  gv::MeshContents contents;
  gv::Mesh back = gv::read_mesh(dir / "t.ply", &contents);
  EXPECT_TRUE(contents.normals);
  EXPECT_FALSE(contents.colours || contents.sphere || contents.material);
  // Zero normals are computed on write.
  EXPECT_NEAR(back.normal(gv::Mesh::VertexHandle(0))[2], 1.0, 1e-12);
}

// An independent reading of the PLY spec (what MeshLab's and Blender's readers rely on): the magic, the
// format line, element and property declarations, end_header, then exactly the promised body bytes.
TEST(Mesh, FileFollowsThePlySpec) {
  gv::test::ScratchFolder dir("mesh-test");
  gv::write_mesh(quad_mesh(), dir / "a.ply");
  std::string bytes = gv::read_text(dir / "a.ply");
  std::size_t end = bytes.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  std::getline(header, line);
  EXPECT_EQ(line, "ply");
  std::getline(header, line);
  EXPECT_EQ(line, "format binary_little_endian 1.0");
  std::size_t body = 0, vertices = 0, faces = 0, vertex_bytes = 0;
  std::vector<std::string> names;
  std::string element;
  while (std::getline(header, line)) {
    std::istringstream w(line);
    std::string k, a, b;
    w >> k >> a >> b;
    if (k == "comment") {
      EXPECT_EQ(line.find('\r'), std::string::npos);
    } else if (k == "element") {
      element = a;
      (a == "vertex" ? vertices : faces) = std::stoul(b);
    } else if (k == "property" && element == "vertex") {
      names.push_back(b);
      vertex_bytes += a == "double" ? 8 : a == "uchar" ? 1 : 0;
      EXPECT_TRUE(a == "double" || a == "uchar") << line;
    } else {
      EXPECT_EQ(line, "property list uchar int vertex_indices");
    }
  }
  std::vector<std::string> expected = {"x", "y", "z", "nx", "ny", "nz", "red", "green", "blue",
                                       "sx", "sy", "sz", "mx", "my", "mz"};
  EXPECT_EQ(names, expected);
  body = vertices * vertex_bytes + faces * (1 + 3 * 4);
  EXPECT_EQ(bytes.size(), end + 11 + body);
}

TEST(Mesh, ReadsAsciiPolygonsAndFloatColours) {
  gv::test::ScratchFolder dir("mesh-test");
  write_bytes(dir / "q.ply", "ply\nformat ascii 1.0\ncomment hand-made\nelement vertex 4\nproperty float x\n"
                             "property float y\nproperty float z\nproperty float red\nproperty float green\n"
                             "property float blue\nelement face 1\nproperty list uchar uint vertex_index\n"
                             "end_header\n0 0 0 1 0 0\n1 0 0 0 1 0\n1 1 0 0 0 1\n0 1 0 1 1 1\n4 0 1 2 3\n");
  gv::MeshContents contents;
  gv::Mesh mesh = gv::read_mesh(dir / "q.ply", &contents);
  EXPECT_EQ(mesh.n_faces(), 2u);
  EXPECT_TRUE(contents.colours);
  EXPECT_FALSE(contents.normals);
  EXPECT_EQ(mesh.color(gv::Mesh::VertexHandle(3)), gv::Mesh::Color(255, 255, 255));
}

TEST(Mesh, BadFilesGiveOneReason) {
  gv::test::ScratchFolder dir("mesh-test");
  EXPECT_EQ(error_of(dir / "missing.ply"), "no such file");
  write_bytes(dir / "empty.ply", "");
  EXPECT_EQ(error_of(dir / "empty.ply"), "empty file");
  testgen("not-a-ply " + dir / "png.ply");
  EXPECT_EQ(error_of(dir / "png.ply"), "not a PLY file (it is a PNG image)");
  testgen("truncated-ply " + dir / "trunc.ply");
  EXPECT_NE(error_of(dir / "trunc.ply").find("truncated"), std::string::npos);
  testgen("bad-index-ply " + dir / "index.ply");
  EXPECT_EQ(error_of(dir / "index.ply"), "face 0 indexes vertex 99 but there are only 3 vertices");
  testgen("nan-ply " + dir / "nan.ply");
  EXPECT_EQ(error_of(dir / "nan.ply"), "vertex 1 has a non-finite position");
  testgen("non-manifold-ply " + dir / "fins.ply");
  EXPECT_EQ(error_of(dir / "fins.ply"),
            "OpenMesh cannot hold this mesh: 3 non-manifold edges (shared by more than two faces)");
  EXPECT_EQ(gv::read_raw_mesh(dir / "fins.ply").F.rows(), 7);

  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                           "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n";
  write_bytes(dir / "neg.ply", head + "3 0 -1 2\n");
  EXPECT_EQ(error_of(dir / "neg.ply"), "face 0 has a negative vertex index -1");
  write_bytes(dir / "rep.ply", head + "3 0 1 1\n");
  EXPECT_EQ(error_of(dir / "rep.ply"), "face 0 repeats vertex 1");
  write_bytes(dir / "word.ply", head + "3 0 one 2\n");
  EXPECT_EQ(error_of(dir / "word.ply"), "PLY body: 'one' is not a number");
  write_bytes(dir / "noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_EQ(error_of(dir / "noend.ply"), "PLY header has no end_header line");
  write_bytes(dir / "type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty quad x\nend_header\n");
  EXPECT_EQ(error_of(dir / "type.ply"), "PLY header line 4: unknown type 'quad'");
  write_bytes(dir / "huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999\n"
                                "property double x\nproperty double y\nproperty double z\nend_header\n");
  EXPECT_NE(error_of(dir / "huge.ply").find("truncated: the header promises 999999999999 vertex"), std::string::npos);
}

TEST(Mesh, WriteIsAtomic) {
  gv::test::ScratchFolder dir("mesh-test");
  EXPECT_THROW(gv::write_mesh(quad_mesh(), dir / "no/such/dir/a.ply"), std::exception);
  EXPECT_TRUE(fs::is_empty(dir.dir));
}

// The shared test meshes are OBJ; the slivers of person_mc_h10mm must survive reading.
TEST(Mesh, ReadsTheSharedObjMeshes) {
  std::string data = std::string(GV_SOURCE_DIR) + "/../shared/data/meshes/";
  if (!fs::exists(data + "person_mc_h10mm.obj")) GTEST_SKIP() << "no " << data << " (../shared/data is not here)";
  gv::Mesh mesh = gv::read_mesh(data + "person_mc_h10mm.obj");
  EXPECT_EQ(mesh.n_vertices(), 26014u);
  EXPECT_EQ(mesh.n_faces(), 52024u);
  EXPECT_EQ(mesh.point(gv::Mesh::VertexHandle(0)), gv::Mesh::Point(-0.758125493, 1.333137, 0.003137));
  int slivers = 0;
  for (auto f : mesh.faces()) slivers += mesh.calc_face_area(f) < 1e-10;
  EXPECT_EQ(slivers, 11);
}

TEST(Mesh, ReadsObjAndOffExactly) {
  gv::test::ScratchFolder dir("mesh-test");
  write_bytes(dir / "q.obj", "# quad\nv 0.1 0 0\nv 1 0 0\nv 1 1 0.123456789012345678\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1 -1/1\n");
  gv::Mesh obj = gv::read_mesh(dir / "q.obj");
  EXPECT_EQ(obj.n_faces(), 2u);
  EXPECT_EQ(obj.point(gv::Mesh::VertexHandle(2))[2], 0.123456789012345678);
  write_bytes(dir / "q.off", "OFF\n4 1 0\n0.1 0 0\n1 0 0\n1 1 0.123456789012345678\n0 1 0\n4 0 1 2 3 255 0 0\n");
  gv::Mesh off = gv::read_mesh(dir / "q.off");
  EXPECT_EQ(off.n_faces(), 2u);
  EXPECT_EQ(off.point(gv::Mesh::VertexHandle(0))[0], 0.1);

  write_bytes(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_EQ(error_of(dir / "bad.obj"), "face 0 indexes vertex 3 but there are only 3 vertices");
  write_bytes(dir / "nan.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(error_of(dir / "nan.obj"), "vertex 1 has a non-finite position");
  write_bytes(dir / "word.obj", "v 0 zero 0\n");
  EXPECT_EQ(error_of(dir / "word.obj"), "line 1: 'zero' is not a number");
  write_bytes(dir / "png.obj", std::string("\x89PNG\r\n\x1a\n\0\0", 10));
  EXPECT_EQ(error_of(dir / "png.obj"), "not an OBJ file (it is a PNG image)");
  write_bytes(dir / "short.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(error_of(dir / "short.off"), "truncated: the file ends before face 1");
  write_bytes(dir / "huge.off", "OFF\n4000000000 2 0\n");
  EXPECT_NE(error_of(dir / "huge.off").find("do not fit the file"), std::string::npos);
  write_bytes(dir / "ply.off", "ply\n");
  EXPECT_EQ(error_of(dir / "ply.off"), "not an OFF file (no OFF header) (it is a PLY file)");
}
