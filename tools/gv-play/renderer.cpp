#include "tools/gv-play/renderer.h"

#include "libshared/error.h"
#include "libshared/octahedral.h"

#include <epoxy/gl.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace gv {

namespace {

const char* character_vertex = R"(
uniform usampler2DArray geometry;
uniform sampler2DArray colour;
uniform int pitch;
uniform int layer;
uniform int stride;
uniform vec3 origin;
uniform vec3 qstep;
uniform mat4 model;
uniform mat4 view_projection;
uniform vec3 eye;
uniform bool has_colour;
const vec3 light = vec3(0.4, -0.5, 1.0) / length(vec3(0.4, -0.5, 1.0));
out vec3 v_colour;

// pack_normal's octahedral encoding (content.h).
vec3 unpack_normal(uint code) {
  vec2 e = vec2(float(code & 255u), float(code >> 8u)) / 127.5 - 1.0;
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  float fold = max(-n.z, 0.0);
  n.xy += vec2(n.x >= 0.0 ? -fold : fold, n.y >= 0.0 ? -fold : fold);
  return n;
}

void main() {
  // A level's vertex row·pitch + col is pixel (row, col)·stride of the full image (level_indices); its
  // normal is the full image's, so that a coarse level keeps the fine level's shading. The row comes
  // from a float division, exact below 2²⁴: a software renderer divides integers one lane at a time.
  int row = int((float(gl_VertexID) + 0.5) / float(pitch));
  ivec2 rc = ivec2(row, gl_VertexID - row * pitch) * stride;
  uvec4 q = texelFetch(geometry, ivec3(rc.y, rc.x, layer), 0);
  vec3 p = origin + vec3(q.xyz) * qstep;
  vec3 normal = unpack_normal(q.w);
  vec4 world = model * vec4(p, 1.0);
  vec3 normal_world = normalize(mat3(model) * normal);
  vec3 to_eye = normalize(eye - world.xyz);
  // An inside-out clip's normals point inwards: the side seen is the one lit.
  if (dot(normal_world, to_eye) < 0.0) normal_world = -normal_world;
  vec3 albedo = has_colour ? texelFetch(colour, ivec3(rc.y, rc.x, layer), 0).rgb : vec3(0.7);
  float diffuse = max(dot(normal_world, light), 0.0);
  float fill = 0.5 + 0.5 * dot(normal_world, to_eye);
  v_colour = albedo * (0.25 * fill + 0.75 * diffuse + 0.1);
  gl_Position = view_projection * world;
}
)";

const char* character_fragment = R"(
in vec3 v_colour;
out vec4 out_colour;
void main() { out_colour = vec4(v_colour, 1.0); }
)";

const char* floor_vertex = R"(
uniform mat4 view_projection;
uniform vec2 centre;
uniform float extent;
out vec2 v_floor;
void main() {
  vec2 corner = vec2((gl_VertexID & 1) == 0 ? -1.0 : 1.0, (gl_VertexID & 2) == 0 ? -1.0 : 1.0);
  v_floor = centre + extent * corner;
  gl_Position = view_projection * vec4(v_floor, 0.0, 1.0);
}
)";

const char* floor_fragment = R"(
uniform vec2 root;
uniform float shadow_radius;
uniform vec2 centre;
uniform float extent;
in vec2 v_floor;
out vec4 out_colour;
void main() {
  // Both grids' lines from one derivative: the 0.25 m grid's is four times the 1 m grid's.
  vec2 width = fwidth(v_floor);
  vec2 coarse = abs(fract(v_floor - 0.5) - 0.5) / width;
  vec2 fine = abs(fract(4.0 * v_floor - 0.5) - 0.5) / (4.0 * width);
  vec3 c = mix(vec3(0.42, 0.44, 0.46), vec3(0.30, 0.32, 0.34), 0.5 - 0.5 * min(min(fine.x, fine.y), 1.0));
  c = mix(c, vec3(0.18, 0.19, 0.20), 1.0 - min(min(coarse.x, coarse.y), 1.0));
  // The contact shadow, a blurred disc under the root, with (1 − d²/2)⁴ for exp(−2d²).
  vec2 r = (v_floor - root) / shadow_radius;
  float disc = max(1.0 - 0.5 * dot(r, r), 0.0);
  disc *= disc;
  c *= 1.0 - 0.6 * disc * disc;
  vec2 q = (v_floor - centre) / extent;
  float fade = clamp((1.0 - dot(q, q)) * 1.2, 0.0, 1.0);
  out_colour = vec4(mix(vec3(0.16, 0.17, 0.19), c, fade), 1.0);
}
)";

const char* text_vertex = R"(
uniform vec4 rect;
out vec2 v_uv;
void main() {
  vec2 corner = vec2((gl_VertexID & 1) == 0 ? 0.0 : 1.0, (gl_VertexID & 2) == 0 ? 0.0 : 1.0);
  v_uv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(rect.xy + corner * rect.zw, 0.0, 1.0);
}
)";

const char* text_fragment = R"(
uniform sampler2D text;
in vec2 v_uv;
out vec4 out_colour;
void main() { out_colour = texture(text, v_uv); }
)";

GLuint compile(GLenum kind, const char* source) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error("", std::string("OpenGL: a shader does not compile: ") + log);
  }
  return s;
}

GLuint program(const char* vertex, const char* fragment) {
  GLuint p = glCreateProgram(), v = compile(GL_VERTEX_SHADER, vertex), f = compile(GL_FRAGMENT_SHADER, fragment);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw Error("", "OpenGL: a shader program does not link");
  return p;
}

Eigen::Matrix4f as_float(const Eigen::Matrix4d& m) { return m.cast<float>(); }

} // namespace

struct Renderer::Gl {
  GLuint framebuffer = 0, colour_buffer = 0, depth_buffer = 0;
  GLuint character = 0, floor = 0, text = 0;
  GLuint empty_vao = 0;
  std::vector<GLuint> level_vao, level_buffer;
  std::vector<GLsizei> level_count;
  std::vector<GLenum> level_type;
  std::vector<GLuint> geometry, colour; // one array texture each per segment
  GLuint text_texture = 0;
  std::string text_shown;
  int text_width = 0, text_height = 0;
  const PlayContent* content = nullptr;
  struct {
    GLint view_projection, model, pitch, layer, stride, origin, qstep, eye, has_colour;
  } at_character{};
  struct {
    GLint view_projection, centre, extent, root, shadow_radius;
  } at_floor{};
  GLint at_text_rect = 0;
};

Renderer::Renderer(const PlayContent& content, int width, int height)
    : gl_(std::make_unique<Gl>()), width_(width), height_(height) {
  Gl& g = *gl_;
  g.content = &content;
  int N = content.size;

  glGenFramebuffers(1, &g.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer);
  glGenRenderbuffers(1, &g.colour_buffer);
  glBindRenderbuffer(GL_RENDERBUFFER, g.colour_buffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.colour_buffer);
  glGenRenderbuffers(1, &g.depth_buffer);
  glBindRenderbuffer(GL_RENDERBUFFER, g.depth_buffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.depth_buffer);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("", "OpenGL: no " + std::to_string(width) + "×" + std::to_string(height) + " framebuffer");

  std::string version = "#version 330 core\n";
  g.character = program((version + character_vertex).c_str(), (version + character_fragment).c_str());
  g.floor = program((version + floor_vertex).c_str(), (version + floor_fragment).c_str());
  g.text = program((version + text_vertex).c_str(), (version + text_fragment).c_str());
  auto at = [](GLuint p, const char* name) { return glGetUniformLocation(p, name); };
  g.at_character = {at(g.character, "view_projection"), at(g.character, "model"), at(g.character, "pitch"),
                    at(g.character, "layer"), at(g.character, "stride"), at(g.character, "origin"),
                    at(g.character, "qstep"), at(g.character, "eye"), at(g.character, "has_colour")};
  g.at_floor = {at(g.floor, "view_projection"), at(g.floor, "centre"), at(g.floor, "extent"), at(g.floor, "root"),
                at(g.floor, "shadow_radius")};
  g.at_text_rect = at(g.text, "rect");
  // The samplers' units never change.
  glUseProgram(g.character);
  glUniform1i(at(g.character, "geometry"), 0);
  glUniform1i(at(g.character, "colour"), 1);
  glUseProgram(g.text);
  glUniform1i(at(g.text, "text"), 2);
  glUseProgram(0);
  glGenVertexArrays(1, &g.empty_vao);

  levels_ = lod_levels(N);
  for (int n : levels_) {
    std::vector<std::uint32_t> indices = level_indices(n);
    GLuint vao = 0, buffer = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
    // 16-bit indices where the level's vertices allow it: half the index traffic.
    if (*std::max_element(indices.begin(), indices.end()) < 65536) {
      std::vector<GLushort> shorts(indices.begin(), indices.end());
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(shorts.size() * sizeof(GLushort)), shorts.data(),
                   GL_STATIC_DRAW);
      texture_bytes_ += shorts.size() * sizeof(GLushort);
      g.level_type.push_back(GL_UNSIGNED_SHORT);
    } else {
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                   GL_STATIC_DRAW);
      texture_bytes_ += indices.size() * sizeof(GLuint);
      g.level_type.push_back(GL_UNSIGNED_INT);
    }
    g.level_vao.push_back(vao);
    g.level_buffer.push_back(buffer);
    g.level_count.push_back(static_cast<GLsizei>(indices.size()));
  }
  glBindVertexArray(0);

  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const auto& s : content.segments) {
    GLuint textures[2];
    glGenTextures(2, textures);
    GLsizei frames = s.header.frames;
    glBindTexture(GL_TEXTURE_2D_ARRAY, textures[0]);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA16UI, N, N, frames, 0, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT,
                 s.geometry.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D_ARRAY, textures[1]);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGB8, N, N, frames, 0, GL_RGB, GL_UNSIGNED_BYTE, s.colour.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    g.geometry.push_back(textures[0]);
    g.colour.push_back(textures[1]);
    texture_bytes_ += s.geometry.size() * sizeof(std::uint16_t) + s.colour.size();
  }
  glGenTextures(1, &g.text_texture);
  if (glGetError() != GL_NO_ERROR)
    throw Error("", "OpenGL: the clips do not fit in texture memory (" + std::to_string(texture_bytes_ >> 20) +
                        " MiB asked for)");
}

Renderer::~Renderer() {
  Gl& g = *gl_;
  glDeleteTextures(static_cast<GLsizei>(g.geometry.size()), g.geometry.data());
  glDeleteTextures(static_cast<GLsizei>(g.colour.size()), g.colour.data());
  glDeleteTextures(1, &g.text_texture);
  glDeleteBuffers(static_cast<GLsizei>(g.level_buffer.size()), g.level_buffer.data());
  glDeleteVertexArrays(static_cast<GLsizei>(g.level_vao.size()), g.level_vao.data());
  glDeleteVertexArrays(1, &g.empty_vao);
  glDeleteProgram(g.character);
  glDeleteProgram(g.floor);
  glDeleteProgram(g.text);
  glDeleteRenderbuffers(1, &g.colour_buffer);
  glDeleteRenderbuffers(1, &g.depth_buffer);
  glDeleteFramebuffers(1, &g.framebuffer);
}

void Renderer::draw(const Frame& f) {
  Gl& g = *gl_;
  const SegmentFrames& s = g.content->segments[f.segment];
  glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer);
  glViewport(0, 0, width_, height_);
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  Eigen::Matrix4f view_projection = as_float(f.projection * f.view);
  Eigen::Vector3f eye = (f.view.inverse() * Eigen::Vector4d(0, 0, 0, 1)).head<3>().cast<float>();
  glBindVertexArray(g.empty_vao);

  auto floor = [&] {
    if (!f.floor) return;
    glDisable(GL_CULL_FACE);
    glUseProgram(g.floor);
    Eigen::Vector2f centre = f.root.head<2>().cast<float>();
    Eigen::Vector3d extent = s.bounds.sizes();
    glUniformMatrix4fv(g.at_floor.view_projection, 1, GL_FALSE, view_projection.data());
    glUniform2f(g.at_floor.centre, centre.x(), centre.y());
    glUniform1f(g.at_floor.extent, 30.0f);
    glUniform2f(g.at_floor.root, centre.x(), centre.y());
    glUniform1f(g.at_floor.shadow_radius, static_cast<float>(std::max(0.15, 0.5 * std::max(extent.x(), extent.y()))));
    glBindVertexArray(g.empty_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  };

  // The character first: the floor behind it then fails the depth test instead of being shaded.
  glUseProgram(g.character);
  // A closed surface shows only its front: culling the back half before setup halves llvmpipe's
  // triangle work.
  glEnable(GL_CULL_FACE);
  glFrontFace(s.counter_clockwise ? GL_CCW : GL_CW);
  int level = std::clamp(f.lod, 0, static_cast<int>(levels_.size()) - 1);
  Eigen::Matrix4f model = f.placement.matrix().cast<float>();
  glUniformMatrix4fv(g.at_character.view_projection, 1, GL_FALSE, view_projection.data());
  glUniformMatrix4fv(g.at_character.model, 1, GL_FALSE, model.data());
  glUniform1i(g.at_character.layer, f.frame);
  glUniform1i(g.at_character.pitch, index_pitch(levels_[level]));
  glUniform1i(g.at_character.stride, (g.content->size - 1) / (levels_[level] - 1));
  glUniform3f(g.at_character.origin, static_cast<float>(s.header.origin.x()), static_cast<float>(s.header.origin.y()),
              static_cast<float>(s.header.origin.z()));
  glUniform3f(g.at_character.qstep, static_cast<float>(s.header.step.x()), static_cast<float>(s.header.step.y()),
              static_cast<float>(s.header.step.z()));
  glUniform3f(g.at_character.eye, eye.x(), eye.y(), eye.z());
  glUniform1i(g.at_character.has_colour, s.header.colour);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, g.geometry[f.segment]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D_ARRAY, g.colour[f.segment]);
  glBindVertexArray(g.level_vao[level]);
  glDrawElements(GL_TRIANGLES, g.level_count[level], g.level_type[level], nullptr);

  floor();

  if (!f.status.empty()) {
    // The status line is drawn on the CPU (OpenCV's Hershey font) and uploaded only when it changes.
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, g.text_texture);
    if (f.status != g.text_shown) {
      int baseline = 0;
      cv::Size size = cv::getTextSize(f.status, cv::FONT_HERSHEY_PLAIN, 1.0, 1, &baseline);
      cv::Mat text(size.height + baseline + 8, size.width + 12, CV_8UC4, cv::Scalar(20, 20, 20, 160));
      cv::putText(text, f.status, cv::Point(6, size.height + 4), cv::FONT_HERSHEY_PLAIN, 1.0,
                  cv::Scalar(235, 235, 235, 255), 1, cv::LINE_AA);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, text.cols, text.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, text.data);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      g.text_shown = f.status;
      g.text_width = text.cols;
      g.text_height = text.rows;
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(g.text);
    float w = 2.0f * g.text_width / width_, h = 2.0f * g.text_height / height_;
    glUniform4f(g.at_text_rect, -1.0f, 1.0f - h, w, h);
    glBindVertexArray(g.empty_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_BLEND);
  }
  glBindVertexArray(0);
}

std::vector<std::uint8_t> Renderer::read_rgb() const {
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width_) * height_ * 3), rows(bottom_up.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  std::size_t stride = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * stride), stride,
                rows.begin() + static_cast<std::ptrdiff_t>(y * stride));
  return rows;
}

void Renderer::present(int window_width, int window_height) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, window_width, window_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

int index_pitch(int n) { return n <= 16 ? 16 : 16 + 256 * ((n - 16 + 255) / 256); }

std::vector<std::uint32_t> level_indices(int n) {
  // Mesa's draw module shades the vertices of each run of 1023 indices afresh, finding repeats in a
  // 256-entry table indexed by vertex number mod 256. Row by row, a 257-wide grid has (r, c + 1) and
  // (r + 1, c) on one entry, and each vertex was shaded five times. Tiles of 14×12 quads (15×13
  // vertices) with a pitch ≡ 16 mod 256 give every vertex of a tile its own entry: 1.2 shadings each.
  constexpr int tile_rows = 14, tile_cols = 12;
  std::vector<std::array<int, 3>> triangles = octahedral_triangles(n);
  int quads = n - 1, pitch = index_pitch(n);
  std::vector<std::uint32_t> indices;
  indices.reserve(triangles.size() * 3);
  for (int r0 = 0; r0 < quads; r0 += tile_rows)
    for (int c0 = 0; c0 < quads; c0 += tile_cols)
      for (int r = r0; r < std::min(r0 + tile_rows, quads); ++r)
        for (int c = c0; c < std::min(c0 + tile_cols, quads); ++c)
          // octahedral_triangles gives each quad's two triangles in turn, quads row by row.
          for (int k = 0; k < 2; ++k)
            for (int i : triangles[2 * static_cast<std::size_t>(r * quads + c) + k])
              indices.push_back(static_cast<std::uint32_t>(i / n * pitch + i % n));
  return indices;
}

int automatic_lod(const std::vector<int>& level_sizes, double pixels) {
  // The coarsest level with a grid row per 4 pixels of height: the character's height spans half to
  // all of an n² image's n − 1 rows, so its triangles' edges are 2 to 4 pixels long, where a finer grid
  // changes neither the silhouette nor the shading visibly but costs four times the triangles.
  int chosen = 0;
  for (std::size_t i = 0; i < level_sizes.size(); ++i)
    if (level_sizes[i] - 1 >= pixels / 4) chosen = static_cast<int>(i);
  return chosen;
}

} // namespace gv
