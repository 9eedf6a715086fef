#pragma once
// The OpenGL 3.3 renderer (needs a current context). At construction every clip's frames go into
// texture arrays once: positions and normals as GL_RGBA16UI (the file's 16 bits, dequantised in the
// vertex shader with the clip's origin and step, and the normal computed at load in 16 bits beside
// them), colours as GL_RGB8. One static index buffer per level of detail holds the octahedral
// triangulation; a vertex's position and normal come from one texel fetched by gl_VertexID, so nothing
// about the geometry is uploaded per frame and a vertex costs one lookup. On a software renderer
// (llvmpipe shades vertices and sets up triangles on one thread) the work per frame is that of the
// vertices and triangles drawn: the indices run tile by tile so that its vertex cache shades each
// vertex about once, a vertex is lit where it is shaded so that a triangle carries one colour to set
// up (at these sizes a triangle covers a pixel or a few), back faces are culled, and the character is
// drawn before the floor so that the floor behind it fails the depth test unshaded. Everything is
// drawn into an offscreen framebuffer of the output size, which is then read back or shown.
#include "libshared/lod_levels.h"
#include "tools/gv-play/content.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gv {

struct Frame {
  int segment = 0, frame = 0;
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity(); // clip coordinates → world
  Eigen::Vector3d root = Eigen::Vector3d::Zero();              // world, for the contact shadow
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity(), projection = Eigen::Matrix4d::Identity();
  int lod = 0;          // index into level_sizes()
  bool floor = true;
  std::string status;   // the on-screen line; empty for none
};

class Renderer {
public:
  Renderer(const PlayContent& content, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void draw(const Frame& frame);
  // The framebuffer as RGB rows from the top, width·height·3 bytes.
  std::vector<std::uint8_t> read_rgb() const;
  // Copies the framebuffer into the window's.
  void present(int window_width, int window_height) const;

  // N of each level: 257, 129, 65 for a 257² clip (every 2nd texel of the level before).
  const std::vector<int>& level_sizes() const { return levels_; }
  std::size_t texture_bytes() const { return texture_bytes_; }
  int width() const { return width_; }
  int height() const { return height_; }

private:
  struct Gl;
  std::unique_ptr<Gl> gl_;
  std::vector<int> levels_;
  std::size_t texture_bytes_ = 0;
  int width_ = 0, height_ = 0;
};

// The vertex numbering of an n² level: pixel (row, col) is vertex row·index_pitch(n) + col.
int index_pitch(int n);
// The octahedral triangulation of an n² level (octahedral_triangles) in that numbering, in the order
// that a software renderer's vertex cache reuses best: tile by tile.
std::vector<std::uint32_t> level_indices(int n);
// The level whose grid is just fine enough for a character `pixels` tall on screen.
int automatic_lod(const std::vector<int>& level_sizes, double pixels);

} // namespace gv
