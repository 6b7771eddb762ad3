#include "estimator/frontend/feature_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "estimator/frontend/depth_association.hpp"
#include "estimator/frontend/fundamental_ransac.hpp"

namespace gf {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kMinPredictedTracks = 10;  // fewer successes with the prediction: retry without
constexpr int kCircleShift = 4;          // sub-pixel bits for the mask circles

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

cv::TermCriteria kltCriteria() {
  return cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
}

int countSet(const std::vector<unsigned char>& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), static_cast<unsigned char>(1)));
}

// Shi-Tomasi score (smaller eigenvalue of the gradient matrix, blockSize 3, Sobel 3, as in
// cv::goodFeaturesToTrack) at an integer corner, from its 7x7 neighbourhood.
double cornerScore(const cv::Mat& gray, const cv::Point2f& c) {
  const int x = cvRound(c.x), y = cvRound(c.y);
  const cv::Rect r = cv::Rect(x - 3, y - 3, 7, 7) & cv::Rect(0, 0, gray.cols, gray.rows);
  cv::Mat eig;
  cv::cornerMinEigenVal(gray(r), eig, 3, 3);
  return eig.at<float>(y - r.y, x - r.x);
}

// Shi-Tomasi corners in the free area of the mask, at least min_dist from each other (OpenCV),
// from every existing feature (checked exactly: the mask circles are rasterised) and with a
// score of at least min_eigen.
std::vector<cv::Point2f> detectCorners(const cv::Mat& gray, const cv::Mat& mask, int want,
                                       const TrackerOptions& o,
                                       const std::vector<cv::Point2f>& existing) {
  std::vector<cv::Point2f> corners, out;
  const int min_dist = o.min_distance_px;
  cv::goodFeaturesToTrack(gray, corners, want, o.quality, min_dist, mask);
  const float d2min = static_cast<float>(min_dist) * static_cast<float>(min_dist);
  for (const cv::Point2f& c : corners) {
    if (o.min_eigen > 0 && cornerScore(gray, c) < o.min_eigen) continue;
    bool free = true;
    for (const cv::Point2f& e : existing) {
      const cv::Point2f d = c - e;
      if (d.x * d.x + d.y * d.y < d2min) {
        free = false;
        break;
      }
    }
    if (free) out.push_back(c);
  }
  return out;
}

}  // namespace

FeatureTracker::FeatureTracker(const TrackerOptions& opt, const CameraModel& cam)
    : opt_(opt), cam_(cam) {
  if (opt.max_features <= 0) throw std::invalid_argument("TrackerOptions: max_features must be > 0");
  if (opt.min_distance_px <= 0) throw std::invalid_argument("TrackerOptions: min_distance_px must be > 0");
  if (opt.klt_window < 3 || opt.klt_window % 2 == 0)
    throw std::invalid_argument("TrackerOptions: klt_window must be odd and >= 3");
  if (opt.klt_levels < 0) throw std::invalid_argument("TrackerOptions: klt_levels must be >= 0");
  if (!(opt.depth_max_m > opt.depth_min_m))
    throw std::invalid_argument("TrackerOptions: depth_max_m must be > depth_min_m");
  if (opt.border_px < 0) throw std::invalid_argument("TrackerOptions: border_px must be >= 0");
}

void FeatureTracker::reset() {
  prev_pyr_.clear();
  prev_.clear();
  has_prev_ = false;
}

void FeatureTracker::checkFrame(const RgbdFrame& f) const {
  if (f.rgb.type() != CV_8UC3 && f.rgb.type() != CV_8UC1)
    throw std::invalid_argument("FeatureTracker: rgb must be CV_8UC3 (BGR) or CV_8UC1");
  if (f.rgb.cols != cam_.width() || f.rgb.rows != cam_.height())
    throw std::invalid_argument("FeatureTracker: rgb size differs from the camera model");
  if (f.depth.empty()) return;
  if (f.depth.type() != CV_16UC1) throw std::invalid_argument("FeatureTracker: depth must be CV_16UC1");
  if (f.depth.size() != f.rgb.size())
    throw std::invalid_argument("FeatureTracker: depth size differs from rgb");
}

cv::Mat FeatureTracker::toGray(const cv::Mat& rgb) const {
  cv::Mat gray;
  if (rgb.type() == CV_8UC1)
    gray = rgb;
  else
    cv::cvtColor(rgb, gray, cv::COLOR_BGR2GRAY);
  if (opt_.equalize) {
    cv::Mat eq;
    cv::createCLAHE(3.0, cv::Size(8, 8))->apply(gray, eq);
    return eq;
  }
  return gray;
}

FrameFeatures FeatureTracker::track(const RgbdFrame& f, const Eigen::Matrix3d* R_prev_cur) {
  checkFrame(f);
  FrameFeatures res;
  res.t_ns = f.t_ns;
  const cv::Scalar m = cv::mean(f.rgb);  // BGR (or gray) channel means
  res.mean_intensity = f.rgb.channels() == 1 ? m[0] : 0.114 * m[0] + 0.587 * m[1] + 0.299 * m[2];
  const Clock::time_point t0 = Clock::now();
  const cv::Mat gray = toGray(f.rgb);
  std::vector<cv::Mat> pyr;
  cv::buildOpticalFlowPyramid(gray, pyr, cv::Size(opt_.klt_window, opt_.klt_window),
                              opt_.klt_levels, true);
  std::vector<Track> tracks;
  if (has_prev_ && !prev_.empty()) trackExisting(pyr, R_prev_cur, tracks, res);
  res.ms_track = msSince(t0);

  const Clock::time_point t1 = Clock::now();
  applyMaskAndDetect(gray, tracks, res);
  res.ms_detect = msSince(t1);

  fillObservations(f, tracks, res);
  prev_.clear();
  for (const FeatureObs& o : res.features) prev_.push_back(Track{o.id, o.age, o.uv, o.xy1});
  prev_pyr_ = std::move(pyr);
  prev_t_ns_ = f.t_ns;
  has_prev_ = true;
  return res;
}

// Pure-rotation prediction: uv_cur = project(R_prev_cur^T * xy1_prev); previous position
// when the predicted point is behind the camera or outside the image.
std::vector<cv::Point2f> FeatureTracker::predict(const Eigen::Matrix3d& R_prev_cur) const {
  std::vector<cv::Point2f> out;
  out.reserve(prev_.size());
  for (const Track& t : prev_) {
    const Eigen::Vector2d uv = cam_.project(R_prev_cur.transpose() * t.xy1);
    if (cam_.inImage(uv, 0.0))
      out.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
    else
      out.push_back(t.uv);
  }
  return out;
}

// KLT prev -> cur; status is 0 for KLT failures and tracks outside the border.
std::vector<unsigned char> FeatureTracker::kltForward(const std::vector<cv::Mat>& pyr,
                                                      const std::vector<cv::Point2f>* guess,
                                                      std::vector<cv::Point2f>& cur) const {
  std::vector<cv::Point2f> prev_pts;
  prev_pts.reserve(prev_.size());
  for (const Track& t : prev_) prev_pts.push_back(t.uv);
  cur = guess ? *guess : prev_pts;
  std::vector<unsigned char> status;
  std::vector<float> err;
  const cv::Size win(opt_.klt_window, opt_.klt_window);
  cv::calcOpticalFlowPyrLK(prev_pyr_, pyr, prev_pts, cur, status, err, win, opt_.klt_levels,
                           kltCriteria(), cv::OPTFLOW_USE_INITIAL_FLOW);
  for (std::size_t i = 0; i < status.size(); ++i)
    if (status[i] && !cam_.inImage(cur[i], opt_.border_px)) status[i] = 0;
  return status;
}

namespace {

// Track cur -> prev and clear status where the round trip misses prev by more than max_px.
// The backward search is seeded like the forward one, mirrored: back_seed = cur - (fwd_seed -
// prev), i.e. at cur itself when the forward track started at prev, so that the check does not
// start at the answer (a seed at prev lets a wrong forward match "come back" by itself).
// Returns the number of rejected tracks.
int flowBackCheck(const std::vector<cv::Mat>& cur_pyr, const std::vector<cv::Mat>& prev_pyr,
                  const std::vector<cv::Point2f>& prev_pts, const std::vector<cv::Point2f>& fwd_seed,
                  const std::vector<cv::Point2f>& cur, int win, int levels, double max_px,
                  std::vector<unsigned char>& status) {
  std::vector<cv::Point2f> back(cur.size());
  for (std::size_t i = 0; i < cur.size(); ++i) back[i] = cur[i] - (fwd_seed[i] - prev_pts[i]);
  std::vector<unsigned char> bstatus;
  std::vector<float> err;
  cv::calcOpticalFlowPyrLK(cur_pyr, prev_pyr, cur, back, bstatus, err, cv::Size(win, win), levels,
                           kltCriteria(), cv::OPTFLOW_USE_INITIAL_FLOW);
  int rejected = 0;
  for (std::size_t i = 0; i < status.size(); ++i) {
    if (!status[i]) continue;
    const cv::Point2f d = back[i] - prev_pts[i];
    if (!bstatus[i] || d.x * d.x + d.y * d.y > max_px * max_px) {
      status[i] = 0;
      ++rejected;
    }
  }
  return rejected;
}

}  // namespace

void FeatureTracker::trackExisting(const std::vector<cv::Mat>& pyr, const Eigen::Matrix3d* R_prev_cur,
                                   std::vector<Track>& out, FrameFeatures& res) {
  std::vector<cv::Point2f> prev_pts, seed, cur;
  for (const Track& t : prev_) prev_pts.push_back(t.uv);
  std::vector<unsigned char> status;
  if (R_prev_cur) {
    seed = predict(*R_prev_cur);
    status = kltForward(pyr, &seed, cur);
    const int need = std::min<int>(kMinPredictedTracks, static_cast<int>(prev_.size()));
    res.used_prediction = countSet(status) >= need;
  }
  if (!res.used_prediction) {
    seed = prev_pts;
    status = kltForward(pyr, nullptr, cur);
  }
  res.n_lost = static_cast<int>(prev_.size()) - countSet(status);

  if (opt_.flow_back)
    res.n_rejected_flowback = flowBackCheck(pyr, prev_pyr_, prev_pts, seed, cur, opt_.klt_window,
                                            opt_.klt_levels, opt_.flow_back_max_px, status);
  std::vector<Eigen::Vector3d> a, b;
  for (std::size_t i = 0; i < prev_.size(); ++i) {
    if (!status[i]) continue;
    out.push_back(Track{prev_[i].id, prev_[i].age + 1, cur[i], prev_[i].xy1});
    a.push_back(prev_[i].xy1);
    b.push_back(cam_.unproject(Eigen::Vector2d(cur[i].x, cur[i].y)));
  }
  if (!opt_.ransac) return;
  const FundamentalRansacOptions ro{opt_.ransac_focal_px, opt_.ransac_px, opt_.ransac_confidence};
  const std::vector<unsigned char> in = fundamentalInliers(a, b, ro);
  std::vector<Track> kept;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (in[i]) kept.push_back(out[i]);
  res.n_rejected_ransac = static_cast<int>(out.size() - kept.size());
  out.swap(kept);
}

// Spacing mask (older features win), then Shi-Tomasi corners in the free area.
void FeatureTracker::applyMaskAndDetect(const cv::Mat& gray, std::vector<Track>& tracks,
                                        FrameFeatures& res) {
  const int b = opt_.border_px;
  cv::Mat mask(gray.size(), CV_8UC1, cv::Scalar(0));
  if (gray.cols > 2 * b && gray.rows > 2 * b)
    mask(cv::Rect(b, b, gray.cols - 2 * b, gray.rows - 2 * b)).setTo(255);
  std::vector<int> order(tracks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) {
    return tracks[i].age != tracks[j].age ? tracks[i].age > tracks[j].age : tracks[i].id < tracks[j].id;
  });
  std::vector<unsigned char> keep(tracks.size(), 0);
  const double s = double(1 << kCircleShift);
  for (int i : order) {
    const cv::Point2f& p = tracks[i].uv;
    if (mask.at<unsigned char>(cvRound(p.y), cvRound(p.x)) == 0) continue;
    keep[i] = 1;
    cv::circle(mask, cv::Point(cvRound(p.x * s), cvRound(p.y * s)),
               cvRound(opt_.min_distance_px * s), cv::Scalar(0), cv::FILLED, cv::LINE_8, kCircleShift);
  }
  std::vector<Track> kept;
  for (std::size_t i = 0; i < tracks.size(); ++i)
    if (keep[i]) kept.push_back(tracks[i]);
  res.n_rejected_mask = static_cast<int>(tracks.size() - kept.size());
  res.n_tracked = static_cast<int>(kept.size());
  tracks.swap(kept);

  const int want = opt_.max_features - res.n_tracked;
  if (want <= 0) return;  // note: maxCorners = 0 would mean "unlimited" in OpenCV
  std::vector<cv::Point2f> existing;
  existing.reserve(tracks.size());
  for (const Track& t : tracks) existing.push_back(t.uv);
  const std::vector<cv::Point2f> corners =
      detectCorners(gray, mask, want, opt_, existing);
  for (const cv::Point2f& c : corners) tracks.push_back(Track{next_id_++, 1, c, Eigen::Vector3d(0, 0, 1)});
  res.n_new = static_cast<int>(corners.size());
}

void FeatureTracker::fillObservations(const RgbdFrame& f, const std::vector<Track>& tracks,
                                      FrameFeatures& res) const {
  const double dt = has_prev_ ? toSec(f.t_ns - prev_t_ns_) : 0.0;
  res.features.clear();
  res.features.reserve(tracks.size());
  for (const Track& t : tracks) {
    FeatureObs o;
    o.id = t.id;
    o.age = t.age;
    o.uv = t.uv;
    o.xy1 = cam_.unproject(Eigen::Vector2d(t.uv.x, t.uv.y));
    o.depth_m = depthAt(f.depth, t.uv, opt_.depth_min_m, opt_.depth_max_m);
    if (t.age > 1 && dt > 0) o.vel = (o.xy1.head<2>() - t.xy1.head<2>()) / dt;
    res.features.push_back(o);
  }
}

}  // namespace gf
