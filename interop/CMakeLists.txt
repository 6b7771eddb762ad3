# Optional interop libraries. They sit above the core (estimator/, sim/, scenarios/), which
# never include them. GF_BUILD_ROS: ROS 1 bag export/import (gf_ros), ON when Debian's ROS 1
# packages are found (tools/setup.sh installs them); -DGF_BUILD_ROS=OFF skips it.
find_path(GF_ROSBAG_INCLUDE rosbag/bag.h)
find_library(GF_ROSBAG_STORAGE_LIB rosbag_storage)
if(GF_ROSBAG_INCLUDE AND GF_ROSBAG_STORAGE_LIB)
  set(gf_ros_default ON)
else()
  set(gf_ros_default OFF)
endif()
option(GF_BUILD_ROS "Build the ROS 1 bag interop (interop/ros, export-rosbag / replay-rosbag)" ${gf_ros_default})
if(GF_BUILD_ROS)
  add_subdirectory(ros)
endif()
