#include "renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <string>

namespace catsim::camera {

double View::fx() const {
  return (width / 2.0) / std::tan(hfov / 2);
}

namespace {

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 nrm;
layout(location = 2) in vec3 col;
uniform mat4 model;
uniform mat4 view;
uniform mat4 proj;
uniform vec3 tint;      // per draw: a car's colour (x < 0: the vertex colours)
out vec3 n;
out vec3 c;
out float zeye;
void main() {
  vec4 e = view * model * vec4(pos, 1.0);
  gl_Position = proj * e;
  zeye = -e.z;
  n = mat3(model) * nrm;
  c = tint.x < 0.0 ? col : tint;
}
)";

const char* kFragment = R"(#version 330 core
in vec3 n;
in vec3 c;
in float zeye;
uniform vec3 sun;
layout(location = 0) out vec4 frag;
layout(location = 1) out float depth;
void main() {
  float lambert = max(dot(normalize(n), sun), 0.0);
  frag = vec4(c * (0.45 + 0.55 * lambert), 1.0);
  depth = zeye;
}
)";

using Mat4 = std::array<float, 16>;  // column-major

Mat4 identity() {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

/// the pose as a model matrix
Mat4 modelOf(const scene::Pose& p) {
  double x = p.qx, y = p.qy, z = p.qz, w = p.qw;
  return {static_cast<float>(1 - 2 * (y * y + z * z)),
          static_cast<float>(2 * (x * y + w * z)),
          static_cast<float>(2 * (x * z - w * y)),
          0,
          static_cast<float>(2 * (x * y - w * z)),
          static_cast<float>(1 - 2 * (x * x + z * z)),
          static_cast<float>(2 * (y * z + w * x)),
          0,
          static_cast<float>(2 * (x * z + w * y)),
          static_cast<float>(2 * (y * z - w * x)),
          static_cast<float>(1 - 2 * (x * x + y * y)),
          0,
          static_cast<float>(p.p.x),
          static_cast<float>(p.p.y),
          static_cast<float>(p.p.z),
          1};
}

/// the camera's view matrix: world -> eye (OpenGL: x right, y up, looking down -z), for a
/// camera that looks along its own x with y left and z up
Mat4 viewOf(const scene::Pose& cam) {
  // inverse rotation R^T and translation -R^T p, then the axis change eye = (-y, z, -x)
  scene::Pose inv{{0, 0, 0}, -cam.qx, -cam.qy, -cam.qz, cam.qw};
  scene::Vec3 t = inv.rotate({-cam.p.x, -cam.p.y, -cam.p.z});
  Mat4 r = modelOf(inv);
  // rows of the world->body rotation are r's columns; body -> eye rows: -y, z, -x
  auto row = [&](int i) { return std::array<float, 3>{r[0 * 4 + i], r[1 * 4 + i], r[2 * 4 + i]}; };
  auto bx = row(0), by = row(1), bz = row(2);
  std::array<float, 3> ex{-by[0], -by[1], -by[2]}, ey{bz[0], bz[1], bz[2]}, ez{-bx[0], -bx[1], -bx[2]};
  float tx = static_cast<float>(-t.y), ty = static_cast<float>(t.z), tz = static_cast<float>(-t.x);
  return {ex[0], ey[0], ez[0], 0, ex[1], ey[1], ez[1], 0, ex[2], ey[2], ez[2], 0, tx, ty, tz, 1};
}

Mat4 projection(const View& v) {
  double f = 1.0 / std::tan(v.hfov / 2);  // x scale; y scale by the aspect
  double aspect = static_cast<double>(v.width) / v.height;
  double n = v.near, fa = v.far;
  Mat4 p{};
  p[0] = static_cast<float>(f);
  p[5] = static_cast<float>(f * aspect);
  p[10] = static_cast<float>(-(fa + n) / (fa - n));
  p[11] = -1;
  p[14] = static_cast<float>(-2 * fa * n / (fa - n));
  return p;
}

struct Mesh {
  GLuint vao{0}, vbo{0};
  GLsizei vertices{0};
};

/// flat-shaded triangles: every vertex carries its face's normal and the object's colour
void appendTriangles(const std::vector<std::array<float, 3>>& v, const std::vector<std::array<uint32_t, 3>>& t,
                     const std::array<float, 3>& color, std::vector<float>& out) {
  for (auto& tri : t) {
    const auto &a = v[tri[0]], &b = v[tri[1]], &c = v[tri[2]];
    float ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2], wx = c[0] - a[0], wy = c[1] - a[1], wz = c[2] - a[2];
    float nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    float len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (len > 0) nx /= len, ny /= len, nz /= len;
    for (const auto* p : {&a, &b, &c}) {
      out.insert(out.end(), {(*p)[0], (*p)[1], (*p)[2], nx, ny, nz, color[0], color[1], color[2]});
    }
  }
}

Mesh upload(const std::vector<float>& data) {
  Mesh m;
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 9 * sizeof(float), reinterpret_cast<void*>(a * 3 * sizeof(float)));
  }
  m.vertices = static_cast<GLsizei>(data.size() / 9);
  glBindVertexArray(0);
  return m;
}

GLuint compile(GLenum kind, const char* src) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(std::string("camera: a shader does not compile: ") + log);
  }
  return s;
}

}  // namespace

struct Renderer::Target {
  GLuint fbo{0}, color{0}, depth_tex{0}, depth_rb{0};
  int width, height;
  bool depth;
  std::vector<uint8_t> rgba;
  std::vector<float> z;
};

struct Renderer::Impl {
  EGLDisplay display{EGL_NO_DISPLAY};
  EGLContext context{EGL_NO_CONTEXT};
  GLuint program{0};
  GLint u_model{-1}, u_view{-1}, u_proj{-1}, u_tint{-1}, u_sun{-1};
  Mesh world, car;
  uint64_t built_for{0};  // the scene build the meshes show (Scene::generation)
  std::vector<std::unique_ptr<Target>> targets;
  std::mutex lock;

  void current() {
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
      throw Error("camera: cannot make the OpenGL context current (EGL error " + std::to_string(eglGetError()) + ")");
  }
  void release() { eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  auto getDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getDisplay) m.display = getDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (m.display == EGL_NO_DISPLAY) m.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  EGLint major = 0, minor = 0;
  if (m.display == EGL_NO_DISPLAY || !eglInitialize(m.display, &major, &minor))
    throw Error("camera: no EGL display (install Mesa: libegl-mesa0 libgl1-mesa-dri)");
  if (!eglBindAPI(EGL_OPENGL_API)) throw Error("camera: EGL has no desktop OpenGL");
  const EGLint config_attrs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  eglChooseConfig(m.display, config_attrs, &config, 1, &n);
  const EGLint ctx_attrs[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  m.context = eglCreateContext(m.display, n > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attrs);
  if (m.context == EGL_NO_CONTEXT)
    throw Error("camera: no OpenGL 3.3 core context (EGL error " + std::to_string(eglGetError()) + ")");
  m.current();
  GLuint vs = compile(GL_VERTEX_SHADER, kVertex), fs = compile(GL_FRAGMENT_SHADER, kFragment);
  m.program = glCreateProgram();
  glAttachShader(m.program, vs);
  glAttachShader(m.program, fs);
  glLinkProgram(m.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  m.u_model = glGetUniformLocation(m.program, "model");
  m.u_view = glGetUniformLocation(m.program, "view");
  m.u_proj = glGetUniformLocation(m.program, "proj");
  m.u_tint = glGetUniformLocation(m.program, "tint");
  m.u_sun = glGetUniformLocation(m.program, "sun");
  m.release();
}

Renderer::~Renderer() = default;

Renderer& Renderer::shared() {
  static Renderer* r = new Renderer();  // never destroyed: Mesa's own exit handlers run last
  return *r;
}

Renderer::Target* Renderer::target(int width, int height, bool depth) {
  auto& m = *impl_;
  std::lock_guard<std::mutex> l(m.lock);
  m.current();
  auto t = std::make_unique<Target>();
  t->width = width, t->height = height, t->depth = depth;
  glGenFramebuffers(1, &t->fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, t->fbo);
  glGenTextures(1, &t->color);
  glBindTexture(GL_TEXTURE_2D, t->color);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t->color, 0);
  glGenTextures(1, &t->depth_tex);
  glBindTexture(GL_TEXTURE_2D, t->depth_tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, width, height, 0, GL_RED, GL_FLOAT, nullptr);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t->depth_tex, 0);
  glGenRenderbuffers(1, &t->depth_rb);
  glBindRenderbuffer(GL_RENDERBUFFER, t->depth_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t->depth_rb);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  m.release();
  if (status != GL_FRAMEBUFFER_COMPLETE) throw Error("camera: the framebuffer is incomplete");
  t->rgba.resize(size_t(width) * height * 4);
  if (depth) t->z.resize(size_t(width) * height);
  m.targets.push_back(std::move(t));
  return m.targets.back().get();
}

void Renderer::render(const scene::Scene& s, const View& v, Target* t, uint8_t* rgb, float* depth) {
  auto& m = *impl_;
  std::lock_guard<std::mutex> l(m.lock);
  m.current();
  if (m.built_for != s.generation()) {
    // the world changed (a new description): upload its meshes once
    std::vector<float> data;
    for (auto& o : s.objects()) appendTriangles(o.vertices, o.triangles, o.color, data);
    if (m.world.vao) glDeleteVertexArrays(1, &m.world.vao), glDeleteBuffers(1, &m.world.vbo);
    m.world = upload(data);
    std::vector<float> car;
    if (!s.vehicleShapes().empty()) {
      const auto& sh = s.vehicleShapes()[0];
      std::vector<std::array<float, 3>> vv;
      std::vector<std::array<uint32_t, 3>> tt;
      auto box = [&](std::array<float, 3> lo, std::array<float, 3> hi) {
        uint32_t b = static_cast<uint32_t>(vv.size());
        for (int i = 0; i < 8; ++i) vv.push_back({i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]});
        const uint32_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
        for (auto& q : f) tt.push_back({b + q[0], b + q[1], b + q[2]});
      };
      box(sh.body_min, sh.body_max);
      appendTriangles(vv, tt, {-1, -1, -1}, car);  // the colour comes per car (tint)
      // four dark wheels under the body
      std::vector<std::array<float, 3>> wv;
      std::vector<std::array<uint32_t, 3>> wt;
      vv.swap(wv), tt.swap(wt);
      float r = sh.wheel_radius, half = sh.wheelbase / 2, y = sh.body_max[1] - 0.12f;
      for (float x : {-half, half})
        for (float side : {-1.f, 1.f}) box({x - r, side * y - 0.12f, 0}, {x + r, side * y + 0.12f, 2 * r});
      std::vector<float> wheels;
      appendTriangles(vv, tt, {0.08f, 0.08f, 0.08f}, wheels);
      car.insert(car.end(), wheels.begin(), wheels.end());
    }
    if (m.car.vao) glDeleteVertexArrays(1, &m.car.vao), glDeleteBuffers(1, &m.car.vbo);
    m.car = upload(car);
    m.built_for = s.generation();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, t->fbo);
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, buffers);
  glViewport(0, 0, t->width, t->height);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  const float sky[4] = {0.62f, 0.76f, 0.92f, 1.0f}, none[4] = {std::numeric_limits<float>::quiet_NaN(), 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, sky);
  glClearBufferfv(GL_COLOR, 1, none);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(m.program);
  Mat4 view = viewOf(v.pose), proj = projection(v), id = identity();
  glUniformMatrix4fv(m.u_view, 1, GL_FALSE, view.data());
  glUniformMatrix4fv(m.u_proj, 1, GL_FALSE, proj.data());
  const float sun[3] = {0.35f, 0.25f, 0.90f};
  float len = std::sqrt(sun[0] * sun[0] + sun[1] * sun[1] + sun[2] * sun[2]);
  glUniform3f(m.u_sun, sun[0] / len, sun[1] / len, sun[2] / len);
  glUniformMatrix4fv(m.u_model, 1, GL_FALSE, id.data());
  glUniform3f(m.u_tint, -1, -1, -1);
  glBindVertexArray(m.world.vao);
  glDrawArrays(GL_TRIANGLES, 0, m.world.vertices);
  glBindVertexArray(m.car.vao);
  for (size_t i = 0; i < s.vehicleShapes().size(); ++i) {
    Mat4 model = modelOf(s.vehiclePose(static_cast<int>(i)));
    glUniformMatrix4fv(m.u_model, 1, GL_FALSE, model.data());
    const auto& c = s.vehicleShapes()[i].color;
    glUniform3f(m.u_tint, c[0], c[1], c[2]);
    glDrawArrays(GL_TRIANGLES, 0, m.car.vertices);
  }
  glBindVertexArray(0);
  // read back (RGBA is the fast path), bottom row first: flip to the image's top-first rows
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, t->width, t->height, GL_RGBA, GL_UNSIGNED_BYTE, t->rgba.data());
  const size_t w = static_cast<size_t>(t->width);
  for (int row = 0; row < t->height; ++row) {
    const uint8_t* src = t->rgba.data() + size_t(t->height - 1 - row) * w * 4;
    uint8_t* dst = rgb + size_t(row) * w * 3;
    for (size_t x = 0; x < w; ++x)
      dst[3 * x] = src[4 * x], dst[3 * x + 1] = src[4 * x + 1], dst[3 * x + 2] = src[4 * x + 2];
  }
  if (depth && t->depth) {
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, t->width, t->height, GL_RED, GL_FLOAT, t->z.data());
    for (int row = 0; row < t->height; ++row)
      std::memcpy(depth + size_t(row) * w, t->z.data() + size_t(t->height - 1 - row) * w, w * sizeof(float));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  m.release();
}

}  // namespace catsim::camera
