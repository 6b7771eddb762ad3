cmake_minimum_required(VERSION 3.20)
project(groundfusion VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GF_WERROR "Treat warnings as errors" OFF)
option(GF_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GF_BUILD_BENCH "Build Google Benchmark programs" ON)
option(GF_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang++ only, separate build dir)" OFF)
option(GF_PCH "Precompile the heavy third-party headers (Eigen, Ceres, OpenCV, JSON, gtest, CLI11) once per target" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra)
if(GF_WERROR)
  add_compile_options(-Werror)
endif()
if(GF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Precompiled headers: every translation unit of the estimator, the sim, the scenarios and the
# tests parses Eigen and most parse Ceres, OpenCV, nlohmann::json or gtest; parsing them once per
# target instead of once per file is the cheapest cut of the CI's two full builds. The sources
# still include what they use (clang-tidy reads them without the PCH, tools/clang_tidy.sh).
set(GF_PCH_COMMON <cmath> <algorithm> <map> <memory> <stdexcept> <string> <vector>
    <Eigen/Core> <Eigen/Geometry> <ceres/ceres.h> <opencv2/core.hpp> <nlohmann/json.hpp>
    <fmt/format.h>)
function(gf_precompile target)
  if(GF_PCH)
    target_precompile_headers(${target} PRIVATE ${GF_PCH_COMMON} ${ARGN})
  endif()
endfunction()

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(Eigen3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs video calib3d features2d)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
# Debian's mujoco::mujoco target names a missing qhull include dir: use the library directly.
find_library(GF_MUJOCO_LIB mujoco REQUIRED)
find_path(GF_MUJOCO_INCLUDE mujoco/mujoco.h REQUIRED)
add_library(gf_mujoco INTERFACE)
target_link_libraries(gf_mujoco INTERFACE ${GF_MUJOCO_LIB})
target_include_directories(gf_mujoco INTERFACE ${GF_MUJOCO_INCLUDE})
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(GeographicLib REQUIRED)
find_package(Threads REQUIRED)

# Where the CLI looks for assets/ and scenarios/ when run from the build tree.
set(GF_SOURCE_DATA_DIR ${CMAKE_SOURCE_DIR})
set(GF_INSTALL_DATA_DIR ${CMAKE_INSTALL_PREFIX}/share/groundfusion)

add_subdirectory(estimator)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(interop)  # optional interop (GF_BUILD_ROS), above the core
add_subdirectory(tools)

if(GF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(render_bench bench/render_bench.cpp)
  target_link_libraries(render_bench PRIVATE gf_sim benchmark::benchmark)
  target_compile_definitions(render_bench PRIVATE GF_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(frontend_bench bench/frontend_bench.cpp)
  target_link_libraries(frontend_bench PRIVATE gf_sim benchmark::benchmark)
  target_compile_definitions(frontend_bench PRIVATE GF_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(backend_bench bench/backend_bench.cpp)
  target_link_libraries(backend_bench PRIVATE gf_estimator benchmark::benchmark)
  target_include_directories(backend_bench PRIVATE ${CMAKE_SOURCE_DIR})
  add_executable(map_bench bench/map_bench.cpp)
  target_link_libraries(map_bench PRIVATE gf_sim benchmark::benchmark)
  target_compile_definitions(map_bench PRIVATE GF_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}")
endif()

if(GF_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(GF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY assets/ DESTINATION share/groundfusion/assets)
install(PROGRAMS tools/plot_run.py DESTINATION share/groundfusion/tools)
install(DIRECTORY scenarios/ DESTINATION share/groundfusion/scenarios FILES_MATCHING PATTERN "*.yaml" PATTERN "*.md")
