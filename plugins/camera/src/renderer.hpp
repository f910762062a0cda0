// Offscreen OpenGL rendering of the shared scene: one EGL surfaceless context per
// process (Mesa's llvmpipe on a CPU-only machine, a GPU's driver where there is one),
// shared by every camera in it; each camera renders into its own framebuffer.
#pragma once

#include <catsim/scene/scene.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace catsim::camera {

/// a camera's view: where it is (world frame; it looks along its own x, y left, z up)
/// and its pinhole
struct View {
  scene::Pose pose;
  int width{640}, height{480};
  double hfov{1.3963};  // rad
  double near{0.02}, far{300};
  /// focal length in pixels, and the principal point (OpenCV's convention: pixel centres
  /// at integer coordinates), as CameraInfo's K says
  [[nodiscard]] double fx() const;
  [[nodiscard]] double cx() const { return (width - 1) / 2.0; }
  [[nodiscard]] double cy() const { return (height - 1) / 2.0; }
};

class Renderer {
 public:
  /// the process's one renderer; throws catsim::Error when no OpenGL 3.3 context can be had
  static Renderer& shared();
  ~Renderer();

  /// a render target of a camera (its framebuffer); owned by the renderer
  struct Target;
  Target* target(int width, int height, bool depth);
  /// draws the scene as seen from `view` into `t`, then reads back `rgb` (width*height*3, the
  /// top row first) and, with a depth target, `depth` (metres along the optical axis, NaN:
  /// nothing). Thread-safe: renders one at a time.
  void render(const scene::Scene& s, const View& view, Target* t, uint8_t* rgb, float* depth);

 private:
  Renderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace catsim::camera
