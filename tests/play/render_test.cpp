// gv-play's renderer on a real OpenGL 3.3 context (Mesa's llvmpipe under Xvfb in CI): an exact sphere
// written as a geometry video, loaded the player's way and drawn through a known camera, must cover the
// pixels whose rays meet the analytic sphere (IoU ≥ 0.99 at full size), at every level of detail.
#include "tools/gv-play/content.h"
#include "tools/gv-play/renderer.h"
#include "tools/gv-play/view.h"

#include "formats/geometry_video.h"
#include "libshared/octahedral.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace {

const Eigen::Vector3d centre(0.3, -0.2, 1.0);
const double radius = 0.5;

std::string sphere_video(int N) {
  auto path = std::filesystem::temp_directory_path() / ("gv-play-sphere-" + std::to_string(N) + ".avi");
  gv::GeometryImage g;
  g.size = N;
  for (int i = 0; i < N * N; ++i)
    g.position.push_back((centre + radius * gv::octahedral_direction(i / N, i % N, N)).cast<float>());
  gv::GeometryVideoHeader h = gv::geometry_video_quantisation(centre.array() - radius, centre.array() + radius,
                                                              false, path.string());
  h.size = N;
  h.level = g.level();
  h.frames = 1;
  h.colour = false;
  gv::GeometryVideoWriter writer(path.string(), h);
  writer.add(g, "sphere");
  writer.finish();
  return path.string();
}

gv::Camera test_camera() {
  gv::Camera c;
  c.name = "cam";
  c.width = 400;
  c.height = 300;
  c.K << 520, 0, 211.3, 0, 515, 143.8, 0, 0, 1;
  Eigen::Vector3d eye(2.6, -1.9, 1.6), forward = (centre + Eigen::Vector3d(0.05, 0.02, -0.03) - eye).normalized();
  Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized(), down = forward.cross(right);
  c.R.row(0) = right;
  c.R.row(1) = down;
  c.R.row(2) = forward;
  c.t = -c.R * eye;
  return c;
}

double silhouette_iou(const gv::Camera& c, const std::vector<std::uint8_t>& rgb) {
  int both = 0, either = 0;
  Eigen::Vector3d eye = c.centre();
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      Eigen::Vector3d d = c.ray(Eigen::Vector2d(u, v));
      Eigen::Vector3d to_centre = centre - eye;
      bool analytic = (to_centre - to_centre.dot(d) * d).norm() < radius;
      const std::uint8_t* p = &rgb[(static_cast<std::size_t>(v) * c.width + u) * 3];
      // The background is (41, 43, 48); the unlit grey sphere is far from it.
      bool drawn = std::abs(p[0] - 41) + std::abs(p[1] - 43) + std::abs(p[2] - 48) > 6;
      both += analytic && drawn;
      either += analytic || drawn;
    }
  return static_cast<double>(both) / either;
}

TEST(Renderer, SphereSilhouetteMatchesTheAnalyticOne) {
  gv::PlayContent content = gv::load_content(sphere_video(257));
  gv::Camera c = test_camera();
  gv::Renderer renderer(content, c.width, c.height);
  ASSERT_EQ(renderer.level_sizes(), (std::vector<int>{257, 129, 65}));
  gv::ViewMatrices v = gv::camera_view(c, 0.05, 100);
  const double least[] = {0.99, 0.99, 0.98};
  for (int lod = 0; lod < 3; ++lod) {
    gv::Frame f;
    f.view = v.view;
    f.projection = v.projection;
    f.floor = false;
    f.lod = lod;
    renderer.draw(f);
    double iou = silhouette_iou(c, renderer.read_rgb());
    std::printf("lod %d (%d²): IoU %.5f\n", lod, renderer.level_sizes()[lod], iou);
    EXPECT_GE(iou, least[lod]) << "at level " << lod;
  }
  EXPECT_EQ(renderer.texture_bytes(), 257u * 257 * 9 + 3 * (2 * 256 * 256 + 2 * 128 * 128 + 2 * 64 * 64) * 4);
}

} // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (!glfwInit()) {
    std::puts("skipped: no display for OpenGL");
    return 77;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(64, 64, "test", nullptr, nullptr);
  if (!window) {
    std::puts("skipped: no OpenGL 3.3 core context");
    glfwTerminate();
    return 77;
  }
  glfwMakeContextCurrent(window);
  int status = RUN_ALL_TESTS();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
