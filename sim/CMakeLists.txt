# The simulator: MuJoCo world, EGL renderer, sensor models, faults. Uses only the estimator's
# measurement types and shared GNSS models.
file(GLOB_RECURSE GF_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gf_sim STATIC ${GF_SIM_SOURCES})
gf_precompile(gf_sim <mujoco/mujoco.h>)
target_include_directories(gf_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(gf_sim PUBLIC gf_estimator gf_mujoco OpenGL::EGL OpenGL::OpenGL)
