#include "tools/gv-play/renderer.h"

#include "libshared/error.h"
#include "libshared/octahedral.h"

#include <epoxy/gl.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace gv {

namespace {

const char* character_vertex = R"(#version 330 core
uniform usampler2DArray geometry;
uniform sampler2DArray colour;
uniform int N;
uniform int layer;
uniform int stride;
uniform vec3 origin;
uniform vec3 qstep;
uniform mat4 model;
uniform mat4 view_projection;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_colour;

// The pixel a neighbour outside the image stands for: a half-turn about the crossed edge's midpoint
// (libshared/octahedral.h).
ivec2 wrap(ivec2 p) {
  int last = N - 1;
  int r = p.x, c = p.y;
  if (r < 0) { r = -r; c = last - c; } else if (r > last) { r = 2 * last - r; c = last - c; }
  if (c < 0) { c = -c; r = last - r; } else if (c > last) { c = 2 * last - c; r = last - r; }
  return ivec2(r, c);
}

vec3 position(ivec2 rc) {
  uvec3 q = texelFetch(geometry, ivec3(rc.y, rc.x, layer), 0).rgb;
  return origin + vec3(q) * qstep;
}

void main() {
  ivec2 rc = ivec2(gl_VertexID / N, gl_VertexID % N);
  vec3 p = position(rc);
  // Central differences at this level's spacing, so a coarse level shades like its own mesh.
  vec3 du = position(wrap(rc + ivec2(0, stride))) - position(wrap(rc - ivec2(0, stride)));
  vec3 dv = position(wrap(rc + ivec2(stride, 0))) - position(wrap(rc - ivec2(stride, 0)));
  vec4 world = model * vec4(p, 1.0);
  v_world = world.xyz;
  v_normal = mat3(model) * cross(du, dv);
  v_colour = texelFetch(colour, ivec3(rc.y, rc.x, layer), 0).rgb;
  gl_Position = view_projection * world;
}
)";

const char* character_fragment = R"(#version 330 core
uniform vec3 eye;
uniform bool has_colour;
in vec3 v_world;
in vec3 v_normal;
in vec3 v_colour;
out vec4 out_colour;
void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(eye - v_world);
  // Whatever the surface's orientation, the side seen is the one lit.
  if (dot(n, to_eye) < 0.0) n = -n;
  vec3 light = normalize(vec3(0.4, -0.5, 1.0));
  vec3 albedo = has_colour ? v_colour : vec3(0.7);
  float diffuse = max(dot(n, light), 0.0);
  float fill = 0.5 + 0.5 * max(dot(n, to_eye), 0.0);
  out_colour = vec4(albedo * (0.25 * fill + 0.75 * diffuse) + 0.1 * albedo, 1.0);
}
)";

const char* floor_vertex = R"(#version 330 core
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

const char* floor_fragment = R"(#version 330 core
uniform vec2 root;
uniform float shadow_radius;
uniform vec2 centre;
uniform float extent;
in vec2 v_floor;
out vec4 out_colour;
float grid(vec2 p, float spacing) {
  vec2 g = abs(fract(p / spacing - 0.5) - 0.5) / fwidth(p / spacing);
  return 1.0 - min(min(g.x, g.y), 1.0);
}
void main() {
  vec3 c = vec3(0.42, 0.44, 0.46);
  c = mix(c, vec3(0.30, 0.32, 0.34), grid(v_floor, 0.25) * 0.5);
  c = mix(c, vec3(0.18, 0.19, 0.20), grid(v_floor, 1.0));
  // The contact shadow: a dark blurred disc under the root, so that direction and speed read.
  float d = length(v_floor - root) / shadow_radius;
  c *= 1.0 - 0.6 * exp(-2.0 * d * d);
  float fade = smoothstep(extent, 0.4 * extent, length(v_floor - centre));
  out_colour = vec4(mix(vec3(0.16, 0.17, 0.19), c, fade), 1.0);
}
)";

const char* text_vertex = R"(#version 330 core
uniform vec4 rect;
out vec2 v_uv;
void main() {
  vec2 corner = vec2((gl_VertexID & 1) == 0 ? 0.0 : 1.0, (gl_VertexID & 2) == 0 ? 0.0 : 1.0);
  v_uv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(rect.xy + corner * rect.zw, 0.0, 1.0);
}
)";

const char* text_fragment = R"(#version 330 core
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
  std::vector<GLuint> level_vao, level_indices;
  std::vector<GLsizei> level_count;
  std::vector<GLuint> geometry, colour; // one array texture each per segment
  GLuint text_texture = 0;
  std::string text_shown;
  int text_width = 0, text_height = 0;
  const PlayContent* content = nullptr;

  GLint at(GLuint p, const char* name) const { return glGetUniformLocation(p, name); }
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

  g.character = program(character_vertex, character_fragment);
  g.floor = program(floor_vertex, floor_fragment);
  g.text = program(text_vertex, text_fragment);
  glGenVertexArrays(1, &g.empty_vao);

  levels_ = lod_levels(N);
  for (std::size_t level = 0; level < levels_.size(); ++level) {
    int n = levels_[level], stride = (N - 1) / (n - 1);
    std::vector<GLuint> indices;
    for (const auto& t : octahedral_triangles(n))
      for (int i : t) indices.push_back(static_cast<GLuint>((i / n) * stride * N + (i % n) * stride));
    GLuint vao = 0, buffer = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                 GL_STATIC_DRAW);
    texture_bytes_ += indices.size() * sizeof(GLuint);
    g.level_vao.push_back(vao);
    g.level_indices.push_back(buffer);
    g.level_count.push_back(static_cast<GLsizei>(indices.size()));
  }
  glBindVertexArray(0);

  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const auto& s : content.segments) {
    GLuint textures[2];
    glGenTextures(2, textures);
    GLsizei frames = s.header.frames;
    glBindTexture(GL_TEXTURE_2D_ARRAY, textures[0]);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGB16UI, N, N, frames, 0, GL_RGB_INTEGER, GL_UNSIGNED_SHORT,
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
  glDeleteBuffers(static_cast<GLsizei>(g.level_indices.size()), g.level_indices.data());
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
  glDisable(GL_CULL_FACE);
  Eigen::Matrix4f view_projection = as_float(f.projection * f.view);
  Eigen::Vector3f eye = (f.view.inverse() * Eigen::Vector4d(0, 0, 0, 1)).head<3>().cast<float>();

  if (f.floor) {
    glUseProgram(g.floor);
    Eigen::Vector2f centre = f.root.head<2>().cast<float>();
    Eigen::Vector3d extent = s.bounds.sizes();
    glUniformMatrix4fv(g.at(g.floor, "view_projection"), 1, GL_FALSE, view_projection.data());
    glUniform2f(g.at(g.floor, "centre"), centre.x(), centre.y());
    glUniform1f(g.at(g.floor, "extent"), 30.0f);
    glUniform2f(g.at(g.floor, "root"), centre.x(), centre.y());
    glUniform1f(g.at(g.floor, "shadow_radius"),
                static_cast<float>(std::max(0.15, 0.5 * std::max(extent.x(), extent.y()))));
    glBindVertexArray(g.empty_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }

  glUseProgram(g.character);
  int level = std::clamp(f.lod, 0, static_cast<int>(levels_.size()) - 1);
  Eigen::Matrix4f model = f.placement.matrix().cast<float>();
  glUniformMatrix4fv(g.at(g.character, "view_projection"), 1, GL_FALSE, view_projection.data());
  glUniformMatrix4fv(g.at(g.character, "model"), 1, GL_FALSE, model.data());
  glUniform1i(g.at(g.character, "N"), g.content->size);
  glUniform1i(g.at(g.character, "layer"), f.frame);
  glUniform1i(g.at(g.character, "stride"), (g.content->size - 1) / (levels_[level] - 1));
  glUniform3f(g.at(g.character, "origin"), static_cast<float>(s.header.origin.x()),
              static_cast<float>(s.header.origin.y()), static_cast<float>(s.header.origin.z()));
  glUniform3f(g.at(g.character, "qstep"), static_cast<float>(s.header.step.x()),
              static_cast<float>(s.header.step.y()), static_cast<float>(s.header.step.z()));
  glUniform3f(g.at(g.character, "eye"), eye.x(), eye.y(), eye.z());
  glUniform1i(g.at(g.character, "has_colour"), s.header.colour);
  glUniform1i(g.at(g.character, "geometry"), 0);
  glUniform1i(g.at(g.character, "colour"), 1);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, g.geometry[f.segment]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D_ARRAY, g.colour[f.segment]);
  glBindVertexArray(g.level_vao[level]);
  glDrawElements(GL_TRIANGLES, g.level_count[level], GL_UNSIGNED_INT, nullptr);

  if (!f.status.empty()) {
    // The status line is drawn on the CPU (OpenCV's Hershey font) and uploaded only when it changes.
    if (f.status != g.text_shown) {
      int baseline = 0;
      cv::Size size = cv::getTextSize(f.status, cv::FONT_HERSHEY_PLAIN, 1.0, 1, &baseline);
      cv::Mat text(size.height + baseline + 8, size.width + 12, CV_8UC4, cv::Scalar(20, 20, 20, 160));
      cv::putText(text, f.status, cv::Point(6, size.height + 4), cv::FONT_HERSHEY_PLAIN, 1.0,
                  cv::Scalar(235, 235, 235, 255), 1, cv::LINE_AA);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, g.text_texture);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, text.cols, text.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, text.data);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      g.text_shown = f.status;
      g.text_width = text.cols;
      g.text_height = text.rows;
    }
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(g.text);
    float w = 2.0f * g.text_width / width_, h = 2.0f * g.text_height / height_;
    glUniform4f(g.at(g.text, "rect"), -1.0f, 1.0f - h, w, h);
    glUniform1i(g.at(g.text, "text"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g.text_texture);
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

std::vector<int> lod_levels(int N) {
  std::vector<int> levels;
  for (int n = N; levels.size() < 3 && n >= 3; n = (n - 1) / 2 + 1) {
    levels.push_back(n);
    if ((n - 1) % 2 != 0 || (n - 1) / 2 + 1 < 65) break;
  }
  return levels;
}

int automatic_lod(const std::vector<int>& level_sizes, double pixels) {
  // A grid row per two pixels of height is as fine as the eye can tell at this size.
  int chosen = 0;
  for (std::size_t i = 0; i < level_sizes.size(); ++i)
    if (level_sizes[i] - 1 >= pixels / 2) chosen = static_cast<int>(i);
  return chosen;
}

} // namespace gv
