#include "estimator/mapping/map_export.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

namespace gf {
namespace {
namespace fs = std::filesystem;

std::string tempPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gf_map_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<MapPoint> samplePoints() {
  std::vector<MapPoint> pts(3);
  pts[0].p = {1.5f, -2.25f, 0.125f};
  pts[0].rgb = {255, 0, 7};
  pts[1].p = {-1e3f, 3.0f, 1e-3f};
  pts[1].rgb = {1, 2, 3};
  pts[2].p = {0, 0, 0};
  return pts;
}

TEST(MapExport, PlyRoundTripAndLayout) {
  const std::string path = tempPath("map.ply");
  const auto pts = samplePoints();
  writePly(path, pts);
  const std::string bytes = slurp(path);
  const std::string end = "end_header\n";
  const std::size_t body = bytes.find(end);
  ASSERT_NE(body, std::string::npos);
  const std::string header = bytes.substr(0, body + end.size());
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(header.find("element vertex 3\n"), std::string::npos);
  EXPECT_NE(header.find("property float x\nproperty float y\nproperty float z\n"
                        "property uchar red\nproperty uchar green\nproperty uchar blue\n"),
            std::string::npos);
  EXPECT_EQ(bytes.size(), header.size() + 3 * 15);  // 3 floats + 3 bytes per vertex
  const auto back = readPly(path);
  ASSERT_EQ(back.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(back[i].p, pts[i].p);
    EXPECT_EQ(back[i].rgb, pts[i].rgb);
  }
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(MapExport, ReadPlyRejectsTruncatedFiles) {
  const std::string path = tempPath("short.ply");
  writePly(path, samplePoints());
  const std::string bytes = slurp(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 4);
  EXPECT_THROW(readPly(path), std::runtime_error);
  std::ofstream(path, std::ios::trunc) << "ply\nformat ascii 1.0\nend_header\n";
  EXPECT_THROW(readPly(path), std::runtime_error);
}

TEST(MapExport, OccupancySliceMarksObstaclesAndFloor) {
  std::vector<MapPoint> pts;
  for (int i = 0; i < 20; ++i) {
    MapPoint floor;
    floor.p = {0.05f * i + 0.01f, 0.01f, 0.0f};
    pts.push_back(floor);
  }
  MapPoint wall;
  wall.p = {0.96f, 0.01f, 0.5f};  // same cell as the last floor point: occupied wins
  pts.push_back(wall);
  MapPoint corner;
  corner.p = {0.01f, 0.51f, 0.0f};
  pts.push_back(corner);
  const std::string path = tempPath("slice.pgm");
  writeOccupancyPgm(path, pts);
  const std::string bytes = slurp(path);
  ASSERT_EQ(bytes.rfind("P5\n", 0), 0u);
  const std::size_t data = bytes.size() - 20 * 11;  // 20 x 11 cells of 5 cm
  EXPECT_NE(bytes.find("\n20 11\n255\n"), std::string::npos);
  const auto cell = [&](int i, int j) { return static_cast<unsigned char>(bytes[data + j * 20 + i]); };
  EXPECT_EQ(cell(0, 10), 254);  // floor, bottom row (y smallest)
  EXPECT_EQ(cell(19, 10), 0);   // wall
  EXPECT_EQ(cell(5, 5), 205);   // never seen
  EXPECT_EQ(cell(0, 0), 254);   // the corner point at y = 0.51
}

}  // namespace
}  // namespace gf
