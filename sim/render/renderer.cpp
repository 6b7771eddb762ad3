// MuJoCo off-screen rendering on EGL. See renderer.hpp.
#include "sim/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "sim/render/egl_context.hpp"

namespace gf::sim {
namespace {

void checkCamera(const mjModel* m, int camera_id) {
  if (!m) throw std::invalid_argument("Renderer: null mjModel");
  if (camera_id < 0 || camera_id >= m->ncam)
    throw std::invalid_argument("Renderer: camera id " + std::to_string(camera_id) +
                                " out of range (model has " + std::to_string(m->ncam) +
                                " cameras)");
}

// Shallow copy of the model with an off-screen buffer large enough and no MSAA. Only the
// vis fields differ; the arrays still belong to `m` (mjr_makeContext only reads them).
mjModel offscreenModel(const mjModel* m, int width, int height, bool shadows) {
  mjModel copy = *m;
  if (!shadows) copy.vis.quality.shadowsize = 0;  // no 4096^2 shadow map to allocate
  copy.vis.global.offwidth = std::max(m->vis.global.offwidth, width);
  copy.vis.global.offheight = std::max(m->vis.global.offheight, height);
  copy.vis.quality.offsamples = 0;
  return copy;
}

}  // namespace

Renderer::Renderer(const mjModel* m, int width, int height)
    : Renderer(m, width, height, RendererOptions{}) {}

Renderer::Renderer(const mjModel* m, int width, int height, const RendererOptions& options)
    : width_(width), height_(height) {
  if (!m) throw std::invalid_argument("Renderer: null mjModel");
  if (width <= 0 || height <= 0) throw std::invalid_argument("Renderer: bad image size");
  rgb_buf_.resize(static_cast<size_t>(width) * height * 3);
  depth_buf_.resize(static_cast<size_t>(width) * height);
  egl_ = std::make_unique<EglContext>();  // throws when EGL is unavailable
  mjr_defaultContext(&con_);
  mjv_defaultScene(&scn_);
  mjv_defaultOption(&opt_);
  mjv_defaultCamera(&cam_);
  mjModel sized = offscreenModel(m, width, height, options.shadows);
  mjr_makeContext(&sized, &con_, mjFONTSCALE_50);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN || con_.offWidth < width || con_.offHeight < height) {
    mjr_freeContext(&con_);
    throw std::runtime_error("Renderer: could not create a " + std::to_string(width) + "x" +
                             std::to_string(height) + " off-screen buffer");
  }
  mjv_makeScene(m, &scn_, m->ngeom + m->nsite + 256);
  for (int g = 0; g < mjNGROUP; ++g) {
    opt_.geomgroup[g] = options.geom_group_visible[g] ? 1 : 0;
    opt_.sitegroup[g] = 0;
  }
  scn_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  scn_.flags[mjRND_REFLECTION] = 0;
  scn_.flags[mjRND_SKYBOX] = 0;
  scn_.flags[mjRND_FOG] = 0;
  scn_.flags[mjRND_HAZE] = 0;
}

Renderer::~Renderer() {
  bool current = true;
  try {
    egl_->makeCurrent();
  } catch (...) {
    current = false;  // e.g. current on another thread: GL objects go with the context below
  }
  if (current) mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
  egl_.reset();
}

void Renderer::render(const mjModel* m, mjData* d, int camera_id, cv::Mat& rgb_bgr8,
                      cv::Mat& depth_m32f, cv::Mat* segment_id32s) {
  checkCamera(m, camera_id);
  if (!d) throw std::invalid_argument("Renderer: null mjData");
  egl_->makeCurrent();
  cam_.type = mjCAMERA_FIXED;
  cam_.fixedcamid = camera_id;
  mjv_updateScene(m, d, &opt_, nullptr, &cam_, mjCAT_STATIC | mjCAT_DYNAMIC, &scn_);
  renderPass(false);
  readColour(rgb_bgr8);
  readDepth(depth_m32f);
  if (segment_id32s) {
    renderPass(true);
    readSegmentation(m, *segment_id32s);
  }
}

void Renderer::renderPass(bool segmentation) {
  scn_.flags[mjRND_SEGMENT] = segmentation ? 1 : 0;
  scn_.flags[mjRND_IDCOLOR] = segmentation ? 1 : 0;
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scn_, &con_);
  mjr_readPixels(rgb_buf_.data(), segmentation ? nullptr : depth_buf_.data(), viewport, &con_);
}

void Renderer::readColour(cv::Mat& rgb_bgr8) {
  cv::Mat gl_rgb(height_, width_, CV_8UC3, rgb_buf_.data());
  cv::Mat flipped;
  cv::flip(gl_rgb, flipped, 0);  // OpenGL rows are bottom first
  cv::cvtColor(flipped, rgb_bgr8, cv::COLOR_RGB2BGR);
}

// Depth buffer d in [0, 1] -> planar depth z = n / (1 - d (1 - n/f)), n/f the frustum planes.
void Renderer::readDepth(cv::Mat& depth_m32f) const {
  const double n = scn_.camera[0].frustum_near;
  const double f = scn_.camera[0].frustum_far;
  const double k = 1.0 - n / f;
  depth_m32f.create(height_, width_, CV_32FC1);
  for (int r = 0; r < height_; ++r) {
    const float* src = depth_buf_.data() + static_cast<size_t>(height_ - 1 - r) * width_;
    float* dst = depth_m32f.ptr<float>(r);
    for (int c = 0; c < width_; ++c) dst[c] = static_cast<float>(n / (1.0 - src[c] * k));
  }
}

// In IDCOLOR mode a pixel's colour is segid + 1 in little-endian RGB bytes (0 = background);
// segid indexes scn.geoms, whose objid is the model geom when objtype is mjOBJ_GEOM.
void Renderer::readSegmentation(const mjModel* m, cv::Mat& segment_id32s) {
  const int nseg = scn_.maxgeom;
  std::vector<int> body_of_segid(static_cast<size_t>(nseg), -1);
  for (int i = 0; i < scn_.ngeom; ++i) {
    const mjvGeom& g = scn_.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < m->ngeom && g.segid >= 0 &&
        g.segid < nseg)
      body_of_segid[static_cast<size_t>(g.segid)] = m->geom_bodyid[g.objid];
  }
  segment_id32s.create(height_, width_, CV_32SC1);
  for (int r = 0; r < height_; ++r) {
    const unsigned char* src = rgb_buf_.data() + static_cast<size_t>(height_ - 1 - r) * width_ * 3;
    int* dst = segment_id32s.ptr<int>(r);
    for (int c = 0; c < width_; ++c) {
      const int id = src[3 * c] | (src[3 * c + 1] << 8) | (src[3 * c + 2] << 16);
      const int segid = id - 1;
      dst[c] = (segid >= 0 && segid < nseg) ? body_of_segid[static_cast<size_t>(segid)] : -1;
    }
  }
}

gf::CameraIntrinsics Renderer::intrinsics(const mjModel* m, int camera_id, int width, int height) {
  checkCamera(m, camera_id);
  const double fovy_rad = m->cam_fovy[camera_id] * (3.14159265358979323846 / 180.0);
  gf::CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * fovy_rad);
  k.fx = k.fy;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  k.distortion = "none";
  k.dist.clear();
  return k;
}

gf::Pose Renderer::T_w_c(const mjModel* m, const mjData* d, int camera_id) {
  checkCamera(m, camera_id);
  const mjtNum* xm = d->cam_xmat + 9 * camera_id;
  Eigen::Matrix3d R_w_mj;
  R_w_mj << xm[0], xm[1], xm[2], xm[3], xm[4], xm[5], xm[6], xm[7], xm[8];
  // Optical frame = MuJoCo camera frame turned 180 deg about its x axis (y down, z forward).
  const Eigen::Matrix3d R_w_c = R_w_mj * Eigen::Vector3d(1, -1, -1).asDiagonal();
  const mjtNum* xp = d->cam_xpos + 3 * camera_id;
  return gf::Pose(Eigen::Quaterniond(R_w_c), Eigen::Vector3d(xp[0], xp[1], xp[2]));
}

}  // namespace gf::sim
