#include "interop/ros/gnss_export.hpp"

#include <filesystem>

namespace gf::ros_interop {

GnssExportInfo writeGnssTopics(const std::string& dataset_dir, const nlohmann::json& /*manifest*/,
                               rosbag::Bag& /*bag*/, const BagTopics& /*topics*/) {
  GnssExportInfo info;
  const std::filesystem::path g = std::filesystem::path(dataset_dir) / "gnss";
  info.present = false;  // GNSS export: see gnss_msgs (filled once datasets carry gnss/)
  (void)g;
  return info;
}

}  // namespace gf::ros_interop
