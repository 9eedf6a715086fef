// gv-testgen rig N WxH OUT.yaml: a ring of N cameras 4 m from the z axis at 1.2 m height, all looking at
// (0,0,1), z up, no distortion: the studio of the synthetic tests.
#include "tests/testgen/testgen.h"

#include "formats/rig.h"
#include "libshared/error.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

gv::Camera ring_camera(int i, int n, int width, int height) {
  gv::Camera c;
  char name[16];
  std::snprintf(name, sizeof name, "cam%02d", i);
  c.name = name;
  c.width = width;
  c.height = height;
  const double angle = 2 * std::numbers::pi * i / n;
  const Eigen::Vector3d centre(4 * std::cos(angle), 4 * std::sin(angle), 1.2);
  const Eigen::Vector3d forward = (Eigen::Vector3d(0, 0, 1) - centre).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  c.R.row(0) = right;
  c.R.row(1) = down;
  c.R.row(2) = forward;
  c.t = -c.R * centre;
  // A 50° horizontal field of view, square pixels, the principal point at the image centre.
  const double f = 0.5 * width / std::tan(25 * std::numbers::pi / 180);
  c.K << f, 0, 0.5 * (width - 1), 0, f, 0.5 * (height - 1), 0, 0, 1;
  return c;
}

int ring(const std::vector<std::string>& args) {
  int n = 0;
  int width = 0;
  int height = 0;
  char x = 0;
  if (args.size() != 3 || std::sscanf(args[0].c_str(), "%d", &n) != 1 || n < 1 || n > 1000 ||
      std::sscanf(args[1].c_str(), "%d%c%d", &width, &x, &height) != 3 || x != 'x')
    throw gv::UsageError("rig N WxH OUT.yaml");
  gv::Rig rig;
  for (int i = 0; i < n; ++i) rig.cameras.push_back(ring_camera(i, n, width, height));
  rig.comment = "gv-testgen ring: " + std::to_string(n) + " cameras at radius 4 m, height 1.2 m, looking at (0,0,1)";
  gv::write_rig(rig, args[2]);
  return 0;
}

GV_TESTGEN("rig", "N WxH OUT.yaml", ring);

} // namespace
