#pragma once
// Registry of gv-testgen's generators; each source file registers its own with GV_TESTGEN.
#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace gv::testgen {

struct Kind {
  std::string usage;
  std::function<int(const std::vector<std::string>&)> run;
};

std::map<std::string, Kind>& registry();

// An icosahedron split `level` times 1-to-4, its vertices on the unit sphere (mesh.cpp).
struct UnitIcosphere {
  std::vector<OpenMesh::Vec3d> points;
  std::vector<std::array<int, 3>> faces;
};
UnitIcosphere unit_icosphere(int level);

struct Register {
  Register(const std::string& name, std::string usage, std::function<int(const std::vector<std::string>&)> run) {
    registry()[name] = Kind{std::move(usage), std::move(run)};
  }
};

} // namespace gv::testgen

#define GV_TESTGEN_CAT2(a, b) a##b
#define GV_TESTGEN_CAT(a, b) GV_TESTGEN_CAT2(a, b)
// GV_TESTGEN("name", "ARGS", [](const std::vector<std::string>& args) { ...; return 0; });
#define GV_TESTGEN(name, usage, fn) \
  static gv::testgen::Register GV_TESTGEN_CAT(gv_testgen_, __LINE__)(name, usage, fn)
