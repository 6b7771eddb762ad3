// EvalResult as JSON and as a human-readable table.
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "scenarios/eval/trajectory_eval.hpp"

namespace gf::eval {
namespace {

nlohmann::json alignmentJson(const Sim3& a, AlignMode mode) {
  const Eigen::Quaterniond q(a.R);
  nlohmann::json j;
  j["mode"] = toString(mode);
  j["scale"] = a.s;
  j["translation_m"] = {a.t.x(), a.t.y(), a.t.z()};
  j["rotation_xyzw"] = {q.x(), q.y(), q.z(), q.w()};
  j["yaw_deg"] = std::atan2(a.R(1, 0), a.R(0, 0)) * 180.0 / M_PI;
  return j;
}

nlohmann::json rpeJson(const RpeResult& r) {
  nlohmann::json j;
  j["delta"] = r.delta;
  j["unit"] = toString(r.unit);
  j["pairs"] = r.trans_m.count;
  j["translation_m"] = r.trans_m.toJson();
  j["rotation_deg"] = r.rot_deg.toJson();
  return j;
}

std::string fmtValue(double v, std::size_t count) {
  return count == 0 ? fmt::format("{:>11}", "n/a") : fmt::format("{:>11.6f}", v);
}

std::string row(const std::string& name, const ErrorStats& s) {
  std::string out = fmt::format("{:<26}", name);
  for (double v : {s.rmse, s.mean, s.median, s.std, s.max}) out += fmtValue(v, s.count);
  return out + fmt::format("{:>9}\n", s.count);
}

std::string deltaLabel(const RpeResult& r) { return fmt::format("RPE {:g} {}", r.delta, toString(r.unit)); }

}  // namespace

nlohmann::json EvalResult::toJson() const {
  nlohmann::json j;
  j["align"] = toString(options.align);
  j["max_dt_s"] = options.max_dt;
  j["rpe_pairing"] = toString(options.rpe_pairing);
  j["poses"] = {{"gt", gt_poses}, {"est", est_poses}, {"matched", matched},
                {"interpolated", interpolated}};
  j["gt_length_m"] = gt_length_m;
  j["matched_length_m"] = matched_length_m;
  j["matched_duration_s"] = matched_duration_s;
  j["alignment"] = alignmentJson(alignment, options.align);
  j["alignment"]["rotation_from_orientations"] = rotation_from_orientations;
  j["alignment"]["rotation_leverage_deg"] = rotation_leverage_deg;
  j["alignment"]["ill_posed"] = alignment_ill_posed;
  j["ate"] = {{"translation_m", ate_trans_m.toJson()}, {"rotation_deg", ate_rot_deg.toJson()}};
  j["rpe"] = nlohmann::json::array();
  for (const auto& r : rpe) j["rpe"].push_back(rpeJson(r));
  return j;
}

std::string EvalResult::table() const {
  const Eigen::Vector3d& t = alignment.t;
  const double yaw = std::atan2(alignment.R(1, 0), alignment.R(0, 0)) * 180.0 / M_PI;
  const double rot = rotationAngleDeg(Eigen::Quaterniond(alignment.R));
  std::string out = fmt::format("Trajectory evaluation (align {}, max dt {:g} s, RPE pairs {})\n",
                                toString(options.align), options.max_dt,
                                toString(options.rpe_pairing));
  out += fmt::format("  poses      gt {}, est {}, matched {} ({} gt interpolated)\n", gt_poses,
                     est_poses, matched, interpolated);
  if (rotation_from_orientations)
    out += "  note       ground truth is a point or a line: alignment rotation from orientations\n";
  if (alignment_ill_posed)
    out += fmt::format("  note       ill-posed alignment: rotating the fit by {:.1f} deg costs no more than the "
                       "residual; the rotation ATE means nothing\n", rotation_leverage_deg);
  out += fmt::format("  length     gt {:.3f} m; matched part {:.3f} m over {:.3f} s\n",
                     gt_length_m, matched_length_m, matched_duration_s);
  out += fmt::format("  alignment  scale {:.6f}, t [{:.4f} {:.4f} {:.4f}] m, yaw {:.3f} deg, "
                     "rotation {:.3f} deg\n\n",
                     alignment.s, t.x(), t.y(), t.z(), yaw, rot);
  out += fmt::format("{:<26}{:>11}{:>11}{:>11}{:>11}{:>11}{:>9}\n", "metric", "rmse", "mean",
                     "median", "std", "max", "count");
  out += row("ATE translation [m]", ate_trans_m);
  out += row("ATE rotation [deg]", ate_rot_deg);
  for (const auto& r : rpe) {
    out += row(deltaLabel(r) + " trans [m]", r.trans_m);
    out += row(deltaLabel(r) + " rot [deg]", r.rot_deg);
  }
  return out;
}

}  // namespace gf::eval
