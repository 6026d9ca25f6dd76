#include "render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/view_volume.hpp"

namespace herbert::render {
namespace {

constexpr const char* kVertexShader = R"(#version 120
attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_clip_from_world;
varying vec3 v_world;
varying vec3 v_normal;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_clip_from_world * world;
}
)";

// Attachment 0: normal turned toward the eye and object id; 1: shaded colour. World positions
// come from the depth buffer and the pixel's ray: on llvmpipe each float target costs raster
// time and read-back, so there is one.
constexpr const char* kFragmentShader = R"(#version 120
varying vec3 v_world;
varying vec3 v_normal;
uniform vec3 u_eye;
uniform float u_object;
uniform vec3 u_colour;
uniform vec3 u_ambient;
uniform vec3 u_to_light;
void main() {
  vec3 n = normalize(v_normal);
  if (dot(n, u_eye - v_world) < 0.0) n = -n;
  gl_FragData[0] = vec4(n, u_object);
  float lambert = max(dot(n, u_to_light), 0.0);
  gl_FragData[1] = vec4(u_colour * (u_ambient + (vec3(1.0) - u_ambient) * lambert), 1.0);
}
)";

// Depth-only frames (the striper's laser view) need no fragment work: llvmpipe runs whatever
// shader is bound for every fragment, even with no colour target. The vertex shader is the same,
// so the depths are the same bits.
constexpr const char* kDepthOnlyFragmentShader = R"(#version 120
void main() {}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log(1024, '\0');
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw std::runtime_error("render: shader does not compile: " + log);
  }
  return shader;
}

/// A linked program and its uniforms (-1: not in this program; GL ignores those).
struct Program {
  GLuint id = 0;
  GLint u_model = -1, u_normal_matrix = -1, u_clip = -1, u_eye = -1, u_object = -1, u_colour = -1, u_ambient = -1,
        u_to_light = -1;
};

Program link(const char* fragment_source) {
  Program p;
  p.id = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  glAttachShader(p.id, vs);
  glAttachShader(p.id, fs);
  glBindAttribLocation(p.id, 0, "a_position");
  glBindAttribLocation(p.id, 1, "a_normal");
  glLinkProgram(p.id);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p.id, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("render: shaders do not link");
  p.u_model = glGetUniformLocation(p.id, "u_model");
  p.u_normal_matrix = glGetUniformLocation(p.id, "u_normal_matrix");
  p.u_clip = glGetUniformLocation(p.id, "u_clip_from_world");
  p.u_eye = glGetUniformLocation(p.id, "u_eye");
  p.u_object = glGetUniformLocation(p.id, "u_object");
  p.u_colour = glGetUniformLocation(p.id, "u_colour");
  p.u_ambient = glGetUniformLocation(p.id, "u_ambient");
  p.u_to_light = glGetUniformLocation(p.id, "u_to_light");
  return p;
}

struct GpuMesh {
  GLuint buffer = 0;
  GLsizei vertices = 0;
  BoundingSphere bounds;
};

}  // namespace

struct Renderer::Impl {
  Program shaded, depth_only;
  std::vector<GpuMesh> meshes;
  /// One framebuffer per image size asked for (a sensor alternating two views would otherwise
  /// reallocate at every frame).
  struct Framebuffer {
    GLuint fbo = 0;
    GLuint attachments[3] = {0, 0, 0};  ///< normal+id, colour, depth
    int width = 0, height = 0;
  };
  std::vector<Framebuffer> framebuffers;
  std::vector<float> rgba;  ///< read-back scratch, kept between frames
  std::vector<double> lefts;  ///< per column: the ray's leftward slope (scratch)
  std::vector<std::pair<double, std::size_t>> order;  ///< instances drawn, nearest centre first (scratch)

  const Framebuffer& framebuffer(int width, int height);
};

const Renderer::Impl::Framebuffer& Renderer::Impl::framebuffer(int width, int height) {
  for (const Framebuffer& f : framebuffers)
    if (f.width == width && f.height == height) return f;
  Framebuffer f;
  glGenFramebuffers(1, &f.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, f.fbo);
  glGenRenderbuffers(3, f.attachments);
  const GLenum formats[3] = {GL_RGBA32F, GL_RGBA8, GL_DEPTH_COMPONENT24};
  for (int i = 0; i < 3; ++i) {
    glBindRenderbuffer(GL_RENDERBUFFER, f.attachments[i]);
    glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, i < 2 ? GL_COLOR_ATTACHMENT0 + i : GL_DEPTH_ATTACHMENT,
                              GL_RENDERBUFFER, f.attachments[i]);
  }
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    glDeleteFramebuffers(1, &f.fbo);
    glDeleteRenderbuffers(3, f.attachments);
    throw std::runtime_error("render: float framebuffer not supported");
  }
  f.width = width;
  f.height = height;
  framebuffers.push_back(f);
  return framebuffers.back();
}

Renderer::Renderer(GlContext& context) : impl_(std::make_unique<Impl>()) {
  context.makeCurrent();
  impl_->shaded = link(kFragmentShader);
  impl_->depth_only = link(kDepthOnlyFragmentShader);
}

Renderer::~Renderer() {
  for (Impl::Framebuffer& f : impl_->framebuffers) {
    glDeleteFramebuffers(1, &f.fbo);
    glDeleteRenderbuffers(3, f.attachments);
  }
  for (GpuMesh& m : impl_->meshes) glDeleteBuffers(1, &m.buffer);
  glDeleteProgram(impl_->shaded.id);
  glDeleteProgram(impl_->depth_only.id);
}

int Renderer::addMesh(const MeshData& mesh) {
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 6);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) interleaved.push_back(mesh.positions[i][k]);
    for (int k = 0; k < 3; ++k) interleaved.push_back(mesh.normals[i][k]);
  }
  GpuMesh gpu;
  gpu.vertices = static_cast<GLsizei>(mesh.positions.size());
  gpu.bounds = boundingSphere(mesh);
  glGenBuffers(1, &gpu.buffer);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
               GL_STATIC_DRAW);
  impl_->meshes.push_back(gpu);
  return static_cast<int>(impl_->meshes.size()) - 1;
}

Frame Renderer::render(const Scene& scene, const Camera& camera, const Passes& passes) {
  Frame frame;
  render(scene, camera, passes, frame);
  return frame;
}

void Renderer::render(const Scene& scene, const Camera& camera, const Passes& passes, Frame& frame) {
  Impl& s = *impl_;
  glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer(camera.width_px, camera.height_px).fbo);
  // Only the targets asked for are written: a depth-only frame (a shadow map) writes none.
  const GLenum draw[2] = {passes.geometry ? GLenum{GL_COLOR_ATTACHMENT0} : GLenum{GL_NONE},
                          passes.colour ? GLenum{GL_COLOR_ATTACHMENT1} : GLenum{GL_NONE}};
  glDrawBuffers(2, draw);
  const bool colour_writes = passes.colour || passes.geometry;
  glColorMask(colour_writes, colour_writes, colour_writes, colour_writes);
  glViewport(0, 0, camera.width_px, camera.height_px);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  // The geometry target is not cleared (16 bytes a pixel, a seventh of a striper render): a pixel
  // no fragment reached keeps the cleared depth, and is read back as no object.
  const float sky[4] = {1, 1, 1, 1};
  if (passes.colour) glClearBufferfv(GL_COLOR, 1, sky);
  glClear(GL_DEPTH_BUFFER_BIT);

  const Program& program = colour_writes ? s.shaded : s.depth_only;
  glUseProgram(program.id);
  const Eigen::Matrix4f clip = camera.clipFromWorld().cast<float>();
  glUniformMatrix4fv(program.u_clip, 1, GL_FALSE, clip.data());
  const Eigen::Vector3f eye = camera.pose.translation().cast<float>();
  glUniform3fv(program.u_eye, 1, eye.data());
  glUniform3fv(program.u_ambient, 1, scene.ambient_rgb.data());
  const Eigen::Vector3f to_light = (-scene.light_direction.normalized()).cast<float>();
  glUniform3fv(program.u_to_light, 1, to_light.data());
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  // Nearest first: llvmpipe tests depth before it shades, so hidden surfaces cost no shading (a
  // sixth of an office camera view). The order decides nothing else, ties of exactly equal
  // depth aside; ids stay instance indices.
  const ViewVolume seen(camera);
  std::vector<std::pair<double, std::size_t>>& order = s.order;
  order.clear();
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& instance = scene.instances[i];
    const GpuMesh& mesh = s.meshes.at(static_cast<std::size_t>(instance.mesh));
    const Eigen::Vector3d centre = instance.pose * mesh.bounds.centre_m;
    if (seen.mayContain(centre, mesh.bounds.radius_m)) order.emplace_back((centre - camera.pose.translation()).squaredNorm(), i);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [distance2, i] : order) {
    const Instance& instance = scene.instances[i];
    const GpuMesh& mesh = s.meshes.at(static_cast<std::size_t>(instance.mesh));
    const Eigen::Matrix4f model = instance.pose.matrix().cast<float>();
    const Eigen::Matrix3f normal_matrix = instance.pose.linear().inverse().transpose().cast<float>();
    glUniformMatrix4fv(program.u_model, 1, GL_FALSE, model.data());
    glUniformMatrix3fv(program.u_normal_matrix, 1, GL_FALSE, normal_matrix.data());
    glUniform1f(program.u_object, static_cast<float>(i));
    glUniform3fv(program.u_colour, 1, scene.materials.at(static_cast<std::size_t>(instance.material)).colour_rgb.data());
    glBindBuffer(GL_ARRAY_BUFFER, mesh.buffer);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glDrawArrays(GL_TRIANGLES, 0, mesh.vertices);
  }
  glDisableVertexAttribArray(0);
  glDisableVertexAttribArray(1);

  frame.width_px = camera.width_px;
  frame.height_px = camera.height_px;
  const std::size_t pixels = static_cast<std::size_t>(camera.width_px) * camera.height_px;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<float>& rgba = s.rgba;
  const double n = camera.near_m, f = camera.far_m;
  if (passes.depth || passes.geometry) {
    frame.depth_m.resize(pixels);
    glReadPixels(0, 0, camera.width_px, camera.height_px, GL_DEPTH_COMPONENT, GL_FLOAT, frame.depth_m.data());
    // Window depth 0..1 back to the forward distance of the eye-space point, in Eigen's arrays
    // (two pixels at a time; the same operations on each as one at a time).
    Eigen::Map<Eigen::ArrayXf> depth(frame.depth_m.data(), static_cast<Eigen::Index>(pixels));
    const double twice_nf = 2 * n * f, sum = f + n, difference = f - n;
    depth = (depth < 1.0f)
                .select((twice_nf / (sum - (2.0 * depth.cast<double>() - 1.0) * difference)).cast<float>(),
                        std::numeric_limits<float>::infinity());
  }
  if (passes.geometry) {
    rgba.resize(pixels * 4);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, camera.width_px, camera.height_px, GL_RGBA, GL_FLOAT, rgba.data());
    frame.position_m.resize(pixels);
    frame.normal.resize(pixels);
    frame.object.resize(pixels);
    // The point at forward distance d on pixel (c, r)'s ray: eye + R (1, left, up) d.
    const Eigen::Matrix3d rotation = camera.pose.linear();
    const Eigen::Vector3d origin = camera.pose.translation();
    const double tan_x = std::tan(camera.fov_x_rad / 2), tan_y = std::tan(camera.fov_y_rad / 2);
    std::vector<double>& lefts = s.lefts;
    lefts.resize(static_cast<std::size_t>(camera.width_px));
    for (int c = 0; c < camera.width_px; ++c)
      lefts[static_cast<std::size_t>(c)] = -(2 * (c + 0.5) / camera.width_px - 1) * tan_x;
    for (int r = 0; r < camera.height_px; ++r) {
      const double up = (2 * (r + 0.5) / camera.height_px - 1) * tan_y;
      for (int c = 0; c < camera.width_px; ++c) {
        const std::size_t p = frame.index(c, r);
        if (frame.depth_m[p] == std::numeric_limits<float>::infinity()) {
          frame.position_m[p] = frame.normal[p] = Eigen::Vector3f::Zero();
          frame.object[p] = -1;
          continue;
        }
        frame.normal[p] = Eigen::Vector3f(rgba[4 * p], rgba[4 * p + 1], rgba[4 * p + 2]);
        // ids are whole numbers: rounded inline (std::lround, a library call, was 3% of a render)
        const float id = rgba[4 * p + 3];
        frame.object[p] = static_cast<std::int32_t>(id + 0.5f);
        const double d = frame.depth_m[p], left = lefts[static_cast<std::size_t>(c)];
        frame.position_m[p] = (origin + rotation * Eigen::Vector3d(d, left * d, up * d)).cast<float>();
      }
    }
  }
  if (passes.colour) {
    frame.colour_rgb.resize(pixels * 3);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, camera.width_px, camera.height_px, GL_RGB, GL_UNSIGNED_BYTE, frame.colour_rgb.data());
  }
  if (!passes.geometry) {
    frame.position_m.clear();
    frame.normal.clear();
    frame.object.clear();
  }
  if (!passes.colour) frame.colour_rgb.clear();
  if (!passes.depth) frame.depth_m.clear();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace herbert::render
