#include "libshared/octahedral.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

namespace {

const int sizes[] = {3, 5, 17, 33, 255, 257};

Eigen::Vector3d direction(int index, int N) { return gv::octahedral_direction(index / N, index % N, N); }

// Signed area of the spherical triangle abc (Van Oosterom & Strackee); positive when counter-clockwise
// seen from outside.
double spherical_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 2.0 * std::atan2(a.dot(b.cross(c)), 1.0 + a.dot(b) + b.dot(c) + c.dot(a));
}

TEST(Octahedral, PolesAndEquator) {
  int N = 17, m = 8;
  EXPECT_NEAR((gv::octahedral_direction(m, m, N) - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-15);
  for (auto [r, c] : {std::pair{0, 0}, {0, 16}, {16, 0}, {16, 16}})
    EXPECT_NEAR((gv::octahedral_direction(r, c, N) - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-15);
  EXPECT_NEAR((gv::octahedral_direction(m, 16, N) - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((gv::octahedral_direction(16, m, N) - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-15);
  for (int r = 0; r <= 16; ++r) {
    int reach = m - std::abs(r - m);
    for (int c : {m - reach, m + reach}) EXPECT_NEAR(gv::octahedral_direction(r, c, N).z(), 0, 1e-15) << r << " " << c;
  }
}

TEST(Octahedral, DirectionPixelRoundTrip) {
  for (int N : sizes) {
    for (int i = 0; i < N * N; ++i) {
      int r = i / N, c = i % N;
      Eigen::Vector2d p = gv::octahedral_pixel(direction(i, N), N);
      EXPECT_GE(p.x(), -1e-9);
      EXPECT_LE(p.x(), N - 1 + 1e-9);
      // A border pixel may come back as its mirror: the two are one point of the sphere.
      auto back = gv::octahedral_direction(p.x(), p.y(), N);
      EXPECT_NEAR((back - direction(i, N)).norm(), 0, 1e-12);
      bool border = r == 0 || c == 0 || r == N - 1 || c == N - 1;
      if (!border) {
        EXPECT_NEAR(p.x(), r, 1e-9);
        EXPECT_NEAR(p.y(), c, 1e-9);
      }
    }
    // Fractional positions too.
    for (double r = 0.25; r < N - 1; r += 0.5 + 1.0 / N)
      for (double c = 0.3; c < N - 1; c += 0.7) {
        Eigen::Vector2d p = gv::octahedral_pixel(gv::octahedral_direction(r, c, N), N);
        EXPECT_NEAR(p.x(), r, 1e-9);
        EXPECT_NEAR(p.y(), c, 1e-9);
      }
  }
}

TEST(Octahedral, BorderIdentities) {
  for (int N : sizes) {
    int last = N - 1;
    auto same = [&](int r0, int c0, int r1, int c1) {
      EXPECT_NEAR((gv::octahedral_direction(r0, c0, N) - gv::octahedral_direction(r1, c1, N)).norm(), 0,
                  1e-14)
          << N << ": (" << r0 << "," << c0 << ") vs (" << r1 << "," << c1 << ")";
    };
    for (int k = 0; k < N; ++k) {
      same(0, k, 0, last - k);
      same(last, k, last, last - k);
      same(k, 0, last - k, 0);
      same(k, last, last - k, last);
    }
    same(0, 0, last, last);
    same(0, last, last, 0);
  }
}

TEST(Octahedral, MirrorIsTheIdentityPairing) {
  for (int N : sizes) {
    int last = N - 1;
    for (int i = 0; i < N * N; ++i) {
      int m = gv::octahedral_mirror(i, N), r = i / N, c = i % N;
      EXPECT_EQ(gv::octahedral_mirror(m, N), i);
      bool border = r == 0 || c == 0 || r == last || c == last;
      if (!border) {
        EXPECT_EQ(m, i);
      }
      EXPECT_NEAR((direction(m, N) - direction(i, N)).norm(), 0, 1e-14);
    }
    // Edge midpoints are the equator's four vertices, each its own mirror.
    int h = last / 2;
    for (int i : {h, h * N, h * N + last, last * N + h}) EXPECT_EQ(gv::octahedral_mirror(i, N), i);
  }
}

TEST(Octahedral, WrapIsTheHalfTurnAcrossEachEdge) {
  for (int N : sizes) {
    int last = N - 1;
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) EXPECT_EQ(gv::octahedral_wrap(r, c, N), (std::array<int, 2>{r, c}));
    for (int d = 1; d < N; ++d) {
      for (int k = 0; k < N; ++k) {
        EXPECT_EQ(gv::octahedral_wrap(-d, k, N), (std::array<int, 2>{d, last - k}));
        EXPECT_EQ(gv::octahedral_wrap(last + d, k, N), (std::array<int, 2>{last - d, last - k}));
        EXPECT_EQ(gv::octahedral_wrap(k, -d, N), (std::array<int, 2>{last - k, d}));
        EXPECT_EQ(gv::octahedral_wrap(k, last + d, N), (std::array<int, 2>{last - k, last - d}));
      }
    }
    // At d = 0 the same half-turn gives the border pixel's mirror: the identities are the wrap's limit.
    for (int k = 0; k < N; ++k) {
      EXPECT_EQ(gv::octahedral_mirror(k, N), last - k);
      EXPECT_EQ(gv::octahedral_mirror(last * N + k, N), last * N + last - k);
      if (k == 0 || k == last) continue; // a corner's mirror is the other corner of its row
      EXPECT_EQ(gv::octahedral_mirror(k * N, N), (last - k) * N);
      EXPECT_EQ(gv::octahedral_mirror(k * N + last, N), (last - k) * N + last);
    }
    // Whatever the pixel outside, the wrap lands inside.
    for (int r = -last; r <= 2 * last; ++r)
      for (int c = -last; c <= 2 * last; ++c) {
        auto [wr, wc] = gv::octahedral_wrap(r, c, N);
        ASSERT_TRUE(wr >= 0 && wr <= last && wc >= 0 && wc <= last) << r << " " << c;
      }
  }
}

TEST(Octahedral, WrappedNeighboursAreNeighboursOnTheSphere) {
  // Every 8-neighbour of a border pixel, through the wrap, is no farther on the sphere than the
  // farthest 8-neighbour inside the image; a reflection or a plain wrap-around would put it far away.
  for (int N : {17, 33, 257}) {
    int last = N - 1;
    auto angle = [&](int r0, int c0, int r1, int c1) {
      return std::acos(std::clamp(
          gv::octahedral_direction(r0, c0, N).dot(gv::octahedral_direction(r1, c1, N)), -1.0, 1.0));
    };
    double inside = 0;
    for (int r = 0; r < last; ++r)
      for (int c = 0; c < last; ++c)
        inside = std::max({inside, angle(r, c, r + 1, c + 1), angle(r + 1, c, r, c + 1)});
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) {
        if (r != 0 && c != 0 && r != last && c != last) continue;
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            auto [wr, wc] = gv::octahedral_wrap(r + dr, c + dc, N);
            EXPECT_LE(angle(r, c, wr, wc), inside * (1 + 1e-12))
                << N << ": (" << r << "," << c << ")+(" << dr << "," << dc << ")";
          }
      }
  }
}

TEST(Octahedral, TrianglesCoverTheSphereOnceOutward) {
  for (int N : sizes) {
    auto triangles = gv::octahedral_triangles(N);
    ASSERT_EQ(triangles.size(), 2u * (N - 1) * (N - 1));
    double total = 0;
    for (const auto& t : triangles) {
      double area = spherical_area(direction(t[0], N), direction(t[1], N), direction(t[2], N));
      EXPECT_GT(area, 0) << N << ": " << t[0] << " " << t[1] << " " << t[2];
      total += area;
    }
    EXPECT_NEAR(total, 4 * std::numbers::pi, 1e-9) << N;
  }
}

TEST(Octahedral, DiagonalsFollowTheOctahedronEdges) {
  // The equator |u| + |v| = 1 must be made of cell diagonals: every edge between two equator pixels
  // that are diagonal neighbours is a triangle edge.
  for (int N : {5, 17, 255}) {
    int h = (N - 1) / 2;
    std::set<std::pair<int, int>> edges;
    for (const auto& t : gv::octahedral_triangles(N))
      for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    auto on_equator = [&](int r, int c) { return std::abs(r - h) + std::abs(c - h) == h; };
    int found = 0;
    for (int r = 0; r + 1 < N; ++r)
      for (int c = 0; c + 1 < N; ++c) {
        if (on_equator(r, c) && on_equator(r + 1, c + 1)) {
          EXPECT_TRUE(edges.count({r * N + c, (r + 1) * N + c + 1})) << r << " " << c;
          ++found;
        }
        if (on_equator(r, c + 1) && on_equator(r + 1, c)) {
          EXPECT_TRUE(edges.count({r * N + c + 1, (r + 1) * N + c})) << r << " " << c;
          ++found;
        }
      }
    EXPECT_EQ(found, 2 * (N - 1)); // the diamond's four edges, h cells each
  }
}

// Hoppe's SphereSample images (octaflat): with the file's rows as our rows, the octahedron vertex −X
// at the centre is our +Z, image +u (−Y) is our +X and image +v (+Z) our +Y, a rotation; so our seam
// identities and our outward triangulation must hold on them.
std::vector<Eigen::Vector3f> read_f32(const std::filesystem::path& path, int N) {
  std::vector<Eigen::Vector3f> g(static_cast<std::size_t>(N) * N);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(g.data()), static_cast<std::streamsize>(g.size() * sizeof(g[0])));
  if (!in) g.clear();
  return g;
}

void check_hoppe(const char* name, int N, float tolerance) {
  auto path = std::filesystem::path(GV_SOURCE_DIR) / "../shared/data/meshes" / name;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path << " (../shared/data is not here)";
  auto g = read_f32(path, N);
  ASSERT_FALSE(g.empty()) << path;
  for (int i = 0; i < N * N; ++i)
    EXPECT_LT((g[i] - g[gv::octahedral_mirror(i, N)]).norm(), tolerance) << name << " pixel " << i;
  int last = N - 1;
  EXPECT_LT((g[0] - g[last * N + last]).norm(), tolerance);

  // Divergence theorem: a closed surface oriented outward encloses a positive volume; the
  // reflected layout would give the opposite sign.
  double volume = 0;
  for (const auto& t : gv::octahedral_triangles(N))
    volume += g[t[0]].cast<double>().dot(g[t[1]].cast<double>().cross(g[t[2]].cast<double>())) / 6.0;
  EXPECT_GT(volume, 0) << name;

  // Neighbours across the seam through the wrap are near on the surface, as near as inside.
  double longest_inside = 0, longest_across = 0;
  for (int r = 1; r < last; ++r)
    for (int c = 1; c < last; ++c)
      longest_inside = std::max<double>(longest_inside, (g[r * N + c] - g[r * N + c + 1]).norm());
  for (int k = 0; k < N; ++k) {
    auto above = gv::octahedral_wrap(-1, k, N), right = gv::octahedral_wrap(k, N, N);
    longest_across = std::max<double>(longest_across, (g[k] - g[above[0] * N + above[1]]).norm());
    longest_across =
        std::max<double>(longest_across, (g[k * N + last] - g[right[0] * N + right[1]]).norm());
  }
  EXPECT_LT(longest_across, 2 * longest_inside) << name;
}

TEST(Octahedral, HoppeBunny257) { check_hoppe("bunny_closed_stanford.gim257_mplSphereSample.f32", 257, 1e-5f); }
TEST(Octahedral, HoppePerson255) { check_hoppe("person_mc_h7p5mm.gim255_mplSphereSample.f32", 255, 1e-4f); }

} // namespace
