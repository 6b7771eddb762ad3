# gf_ros: ROS 1 bag export/import on Debian's ROS 1 packages (rosbag_storage + message headers).
# Only this library and the CLI subcommands built with it include ROS headers.
set(gf_ros_libs rosbag_storage roscpp_serialization rostime cpp_common console_bridge roslz4)
set(gf_ros_link "")
foreach(l ${gf_ros_libs})
  find_library(GF_ROS_LIB_${l} ${l} REQUIRED)
  list(APPEND gf_ros_link ${GF_ROS_LIB_${l}})
endforeach()
find_package(Boost REQUIRED COMPONENTS filesystem)
# Debian's rosbag/bag.h pulls pluginlib -> class_loader -> rcpputils/rcutils/ament_index headers,
# each installed under its own include folder.
set(gf_ros_incs "")
foreach(h pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
          rcutils/types.h ament_index_cpp/get_package_prefix.hpp)
  string(REGEX REPLACE "/.*" "" sub ${h})
  find_path(GF_ROS_INC_${sub} ${h} PATHS /usr/include/${sub} NO_DEFAULT_PATH REQUIRED)
  list(APPEND gf_ros_incs ${GF_ROS_INC_${sub}})
endforeach()

# gnss_comm message types (GVINS): C++ headers generated from our .msg files by gencpp.
file(GLOB gf_gnss_msgs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/msg/*.msg)
set(gf_msg_out ${CMAKE_CURRENT_BINARY_DIR}/gen/gnss_comm)
set(gf_msg_headers "")
foreach(m ${gf_gnss_msgs})
  get_filename_component(n ${m} NAME_WE)
  add_custom_command(OUTPUT ${gf_msg_out}/${n}.h
    COMMAND /usr/bin/python3 /usr/lib/gencpp/gen_cpp.py ${m} -p gnss_comm
            -Ignss_comm:${CMAKE_CURRENT_SOURCE_DIR}/msg -Istd_msgs:/usr/share/std_msgs/msg
            -o ${gf_msg_out} -e /usr/share/gencpp
    DEPENDS ${gf_gnss_msgs} VERBATIM)
  list(APPEND gf_msg_headers ${gf_msg_out}/${n}.h)
endforeach()
add_custom_target(gf_ros_msgs DEPENDS ${gf_msg_headers})

# For the libFuzzer build (fuzz/CMakeLists.txt compiles the bag reader sources instrumented).
set(GF_ROS_LINK ${gf_ros_link} CACHE INTERNAL "ROS 1 libraries of gf_ros")
set(GF_ROS_INCS ${GF_ROSBAG_INCLUDE} ${gf_ros_incs} CACHE INTERNAL "ROS 1 include folders of gf_ros")
set(GF_ROS_GEN_INC ${CMAKE_CURRENT_BINARY_DIR}/gen CACHE INTERNAL "generated gnss_comm headers")

file(GLOB gf_ros_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gf_ros STATIC ${gf_ros_srcs})
add_dependencies(gf_ros gf_ros_msgs)
target_include_directories(gf_ros PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_include_directories(gf_ros SYSTEM PUBLIC ${GF_ROSBAG_INCLUDE} ${gf_ros_incs})
target_link_libraries(gf_ros PUBLIC gf_estimator ${gf_ros_link} Boost::filesystem)
