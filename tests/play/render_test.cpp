// gv-play's renderer on a real OpenGL 3.3 context (Mesa's llvmpipe under Xvfb in CI): an exact sphere
// written as a geometry video, loaded the player's way and drawn through a known camera, must cover the
// pixels whose rays meet the analytic sphere (IoU ≥ 0.99 at full size), at every level of detail, and
// show its near side (back faces are culled by the clip's own orientation, also for an inside-out one).
#include "tools/gv-play/content.h"
#include "tests/scratch_dir.h"
#include "tools/gv-play/renderer.h"
#include "tools/gv-play/view.h"
#include "tools/gv-play/window.h"

#include "formats/geometry_video.h"
#include "libshared/error.h"
#include "libshared/octahedral.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

namespace {

const Eigen::Vector3d centre(0.3, -0.2, 1.0);
const double radius = 0.5;

const Eigen::Vector3d eye(2.6, -1.9, 1.6);

// The sphere coloured red on the half that faces the test camera and blue on the far half; `inside_out`
// mirrors the parameterization (x → −x), so that its triangles run clockwise seen from outside.
std::string sphere_video(int N, bool inside_out = false) {
  static const std::filesystem::path dir = gv::test::scratch_dir("play-render-test");
  auto path = dir / ("sphere-" + std::to_string(N) + (inside_out ? "-mirrored" : "") + ".avi");
  gv::GeometryImage g;
  g.size = N;
  for (int i = 0; i < N * N; ++i) {
    Eigen::Vector3d d = gv::octahedral_direction(i / N, i % N, N);
    if (inside_out) d.x() = -d.x();
    g.position.push_back((centre + radius * d).cast<float>());
    bool near = d.dot(eye - centre) > 0;
    g.colour.push_back(near ? Eigen::Vector3f(1, 0, 0) : Eigen::Vector3f(0, 0, 1));
  }
  gv::GeometryVideoHeader h = gv::geometry_video_quantisation(centre.array() - radius, centre.array() + radius,
                                                              false, path.string());
  h.size = N;
  h.level = g.level();
  h.frames = 1;
  h.colour = true;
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
  Eigen::Vector3d forward = (centre + Eigen::Vector3d(0.05, 0.02, -0.03) - eye).normalized();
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
      // The background is (41, 43, 48); the lit sphere, red or blue, is far from it.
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
  // Positions with normals (4 × 16 bits) and colour (3 × 8) per texel; 32-bit indices for 257², 16-bit below.
  EXPECT_EQ(renderer.texture_bytes(), 257u * 257 * 11 + 3 * 2 * 256 * 256 * 4 + 3 * (2 * 128 * 128 + 2 * 64 * 64) * 2);
}

TEST(Renderer, ShowsTheNearSideWhateverTheClipsOrientation) {
  gv::Camera c = test_camera();
  for (bool inside_out : {false, true}) {
    gv::PlayContent content = gv::load_content(sphere_video(65, inside_out));
    EXPECT_EQ(content.segments[0].counter_clockwise, !inside_out);
    gv::Renderer renderer(content, c.width, c.height);
    gv::ViewMatrices v = gv::camera_view(c, 0.05, 100);
    gv::Frame f;
    f.view = v.view;
    f.projection = v.projection;
    f.floor = false;
    renderer.draw(f);
    std::vector<std::uint8_t> rgb = renderer.read_rgb();
    Eigen::Vector2d at = c.project(centre);
    const std::uint8_t* p = &rgb[(static_cast<std::size_t>(std::lround(at.y())) * c.width + std::lround(at.x())) * 3];
    EXPECT_GT(p[0], 100) << (inside_out ? "inside-out" : "outward") << " sphere";
    EXPECT_LT(p[2], 40) << (inside_out ? "inside-out" : "outward") << " sphere";
  }
}

TEST(AutomaticLod, PicksTheCoarsestLevelWithARowPerFourPixels) {
  const std::vector<int> levels{257, 129, 65};
  EXPECT_EQ(gv::automatic_lod(levels, 100), 2);
  EXPECT_EQ(gv::automatic_lod(levels, 256), 2);
  EXPECT_EQ(gv::automatic_lod(levels, 330), 1); // the follow camera's view of a character at 720×576
  EXPECT_EQ(gv::automatic_lod(levels, 512), 1);
  EXPECT_EQ(gv::automatic_lod(levels, 900), 0);
  EXPECT_EQ(gv::automatic_lod({65}, 900), 0);
}

TEST(LevelIndices, HoldTheOctahedralTrianglesInACacheFriendlyOrder) {
  for (int n : {257, 129, 65}) {
    int pitch = gv::index_pitch(n);
    std::vector<std::uint32_t> indices = gv::level_indices(n);
    std::vector<std::array<std::uint32_t, 3>> drawn, expected;
    for (std::size_t i = 0; i < indices.size(); i += 3) drawn.push_back({indices[i], indices[i + 1], indices[i + 2]});
    for (const auto& t : gv::octahedral_triangles(n)) {
      std::array<std::uint32_t, 3> renumbered{};
      for (int k = 0; k < 3; ++k) renumbered[k] = static_cast<std::uint32_t>(t[k] / n * pitch + t[k] % n);
      expected.push_back(renumbered);
    }
    std::sort(drawn.begin(), drawn.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(drawn, expected) << n << "²";
    // Mesa's draw module: runs of 1023 indices, repeats found in a table of 256 by index mod 256.
    std::size_t shaded = 0;
    for (std::size_t start = 0; start < indices.size(); start += 1023) {
      std::vector<std::int64_t> table(256, -1);
      for (std::size_t i = start; i < std::min(indices.size(), start + 1023); ++i)
        if (std::exchange(table[indices[i] % 256], indices[i]) != indices[i]) ++shaded;
    }
    std::printf("%d²: each vertex shaded %.2f times\n", n, static_cast<double>(shaded) / (n * n));
    EXPECT_LT(shaded, 1.25 * n * n) << n << "²";
  }
}

} // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  try {
    gv::Window window(64, 64, "test", false, false); // gv-play's own window and context
    return RUN_ALL_TESTS();
  } catch (const gv::Error& e) {
    std::printf("skipped: %s\n", e.what());
    return 77;
  }
}
