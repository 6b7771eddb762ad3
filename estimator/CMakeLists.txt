# The estimator: never depends on MuJoCo, the sim or scenarios. Runs on real data unchanged.
file(GLOB_RECURSE GF_ESTIMATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gf_estimator STATIC ${GF_ESTIMATOR_SOURCES})
gf_precompile(gf_estimator)
target_include_directories(gf_estimator PUBLIC ${CMAKE_SOURCE_DIR} ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(gf_estimator PUBLIC Eigen3::Eigen Ceres::ceres ${OpenCV_LIBS} yaml-cpp
                      nlohmann_json::nlohmann_json fmt::fmt ${GeographicLib_LIBRARIES} Threads::Threads)
