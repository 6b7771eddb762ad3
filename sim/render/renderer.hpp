// Headless RGB-D (+ segmentation) renderer of a MuJoCo model's fixed camera, on an off-screen
// EGL context (Mesa surfaceless, llvmpipe on machines without a GPU).
//
// Output per frame: registered RGB (BGR, OpenCV order), planar depth in metres along the
// optical axis (pixels showing nothing read zfar), and optionally the MuJoCo body id per pixel.
// Shadows, reflections, skybox and MSAA are off (each costs 15-30 ms per frame on llvmpipe).
// Geoms in groups 3-5 are not drawn by default: put robot geoms that would block the robot's
// own camera in one of those groups (or change RendererOptions::geom_group_visible).
//
// Threading: a Renderer's GL context is made current on the thread calling render(); use one
// Renderer per thread. The model passed to render() must be the one given to the constructor
// (textures and meshes are uploaded once).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include "estimator/types/calibration.hpp"
#include "estimator/types/pose.hpp"

namespace gf::sim {

class EglContext;

struct RendererOptions {
  std::array<bool, mjNGROUP> geom_group_visible = {true, true, true, false, false, false};
  bool shadows = false;  // true: MuJoCo's shadow maps (+~25 ms per 640x480 frame on llvmpipe)
};

class Renderer {
 public:
  /// Creates the EGL display + context, the MuJoCo GL context and an off-screen buffer of at
  /// least width x height (the model's <visual><global offwidth offheight> is raised if smaller
  /// and its MSAA samples are ignored). Throws std::runtime_error when EGL is unavailable.
  Renderer(const mjModel* m, int width, int height);
  Renderer(const mjModel* m, int width, int height, const RendererOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders camera `camera_id` at the state in `d` (call mj_forward/mj_step first so that
  /// cam_xpos/geom_xpos are current). Outputs are (re)allocated to height x width:
  ///   rgb_bgr8      CV_8UC3, BGR
  ///   depth_m32f    CV_32FC1, planar depth along the optical axis, m
  ///   segment_id32s CV_32SC1, MuJoCo body id of the geom seen at each pixel, -1 = nothing
  ///                 (a second render pass, only when the pointer is non-null)
  void render(const mjModel* m, mjData* d, int camera_id, cv::Mat& rgb_bgr8, cv::Mat& depth_m32f,
              cv::Mat* segment_id32s = nullptr);

  /// Pinhole intrinsics of camera `camera_id` at width x height: fy = (H/2)/tan(fovy/2),
  /// fx = fy, cx = (W-1)/2, cy = (H-1)/2, no distortion. Throws on a bad camera id.
  static gf::CameraIntrinsics intrinsics(const mjModel* m, int camera_id, int width, int height);

  /// Pose of the camera's optical frame (x right, y down, z forward) in the world, from
  /// d->cam_xpos / cam_xmat (MuJoCo cameras look along their -z with +y up).
  static gf::Pose T_w_c(const mjModel* m, const mjData* d, int camera_id);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void renderPass(bool segmentation);
  void readColour(cv::Mat& rgb_bgr8);
  void readDepth(cv::Mat& depth_m32f) const;
  void readSegmentation(const mjModel* m, cv::Mat& segment_id32s);

  int width_ = 0, height_ = 0;  // px
  std::unique_ptr<EglContext> egl_;
  mjrContext con_;
  mjvScene scn_;
  mjvOption opt_;
  mjvCamera cam_;
  std::vector<unsigned char> rgb_buf_;  // RGB, bottom row first (OpenGL order)
  std::vector<float> depth_buf_;        // depth buffer values in [0, 1], bottom row first
};

}  // namespace gf::sim
