#include "estimator/mapping/map_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "estimator/io/atomic_file.hpp"

namespace gf {
namespace {

constexpr std::size_t kVertexBytes = 3 * sizeof(float) + 3;

// Little-endian float bytes (the host is checked once: x86/ARM Linux are little-endian).
void putFloat(std::string& buf, float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  for (int k = 0; k < 4; ++k) buf.push_back(static_cast<char>((u >> (8 * k)) & 0xff));
}

float getFloat(const unsigned char* b) {
  const std::uint32_t u = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                          std::uint32_t(b[3]) << 24;
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}

std::string plyHeader(std::size_t n) {
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\ncomment Ground-Fusion dense colour map (m)\n"
    << "element vertex " << n << "\nproperty float x\nproperty float y\nproperty float z\n"
    << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  return h.str();
}

}  // namespace

void writePly(const std::string& path, const std::vector<MapPoint>& points) {
  std::string body;
  body.reserve(points.size() * kVertexBytes);
  for (const MapPoint& p : points) {
    for (int k = 0; k < 3; ++k) putFloat(body, p.p[k]);
    for (int k = 0; k < 3; ++k) body.push_back(static_cast<char>(p.rgb[k]));
  }
  writeFileAtomically(path, [&](std::ostream& o) {
    o << plyHeader(points.size());
    o.write(body.data(), static_cast<std::streamsize>(body.size()));
  });
}

std::vector<MapPoint> readPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("readPly: cannot open " + path);
  std::string line, header;
  std::size_t n = 0;
  bool vertex = false;
  while (std::getline(in, line) && line != "end_header") {
    header += line + "\n";
    if (line.rfind("element vertex ", 0) == 0) {
      n = std::stoul(line.substr(15));
      vertex = true;
    }
  }
  if (!vertex || header + "end_header\n" != plyHeader(n))
    throw std::runtime_error("readPly: " + path + ": not a binary little-endian xyz+rgb PLY as written by writePly");
  std::string body(n * kVertexBytes, '\0');
  in.read(body.data(), static_cast<std::streamsize>(body.size()));
  if (static_cast<std::size_t>(in.gcount()) != body.size())
    throw std::runtime_error("readPly: " + path + ": file shorter than its vertex count");
  std::vector<MapPoint> out(n);
  const auto* b = reinterpret_cast<const unsigned char*>(body.data());
  for (std::size_t i = 0; i < n; ++i, b += kVertexBytes) {
    out[i].p = Eigen::Vector3f(getFloat(b), getFloat(b + 4), getFloat(b + 8));
    out[i].rgb = {b[12], b[13], b[14]};
  }
  return out;
}

void writeOccupancyPgm(const std::string& path, const std::vector<MapPoint>& points,
                       const OccupancySliceOptions& o) {
  if (points.empty()) throw std::runtime_error("writeOccupancyPgm: no points");
  Eigen::Vector2f lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
  for (const auto& p : points) {
    lo = lo.cwiseMin(p.p.head<2>());
    hi = hi.cwiseMax(p.p.head<2>());
  }
  const float cell = static_cast<float>(o.cell_m);
  const int w = static_cast<int>(std::floor((hi.x() - lo.x()) / cell)) + 1;
  const int h = static_cast<int>(std::floor((hi.y() - lo.y()) / cell)) + 1;
  if (static_cast<double>(w) * h > 1e8) throw std::runtime_error("writeOccupancyPgm: grid too large");
  std::string px(static_cast<std::size_t>(w) * h, static_cast<char>(205));
  for (const auto& p : points) {
    const int i = static_cast<int>((p.p.x() - lo.x()) / cell);
    const int j = h - 1 - static_cast<int>((p.p.y() - lo.y()) / cell);
    char& c = px[static_cast<std::size_t>(j) * w + i];
    if (p.p.z() >= o.obstacle_z_min && p.p.z() <= o.obstacle_z_max) c = 0;
    else if (p.p.z() <= o.floor_z_max && c != 0) c = static_cast<char>(254);
  }
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "P5\n# resolution " << o.cell_m << " m, origin " << lo.x() << " " << lo.y() << " m\n"
        << w << " " << h << "\n255\n";
    out.write(px.data(), static_cast<std::streamsize>(px.size()));
  });
}

}  // namespace gf
