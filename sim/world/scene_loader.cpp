#include "sim/world/scene_loader.hpp"

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gf::sim {
namespace fs = std::filesystem;

namespace {

// Throws unless the path names a readable regular file.
fs::path requireFile(const std::string& path, const char* what) {
  if (path.empty()) throw std::runtime_error(std::string("sim: no ") + what + " file given");
  std::error_code ec;
  const fs::path p = fs::absolute(fs::path(path), ec).lexically_normal();
  if (ec || !fs::is_regular_file(p, ec)) {
    throw std::runtime_error(std::string("sim: ") + what + " file not found: " + path);
  }
  return p;
}

// The wrapper's text: includes relative to the world's directory (MuJoCo 2.2.2 concatenates
// the main file's directory and the include path, so absolute includes do not work).
std::string wrapperXml(const fs::path& world, const fs::path& robot) {
  const fs::path dir = world.parent_path();
  const std::string w = world.filename().string();
  const std::string r = fs::relative(robot, dir).generic_string();
  return "<mujoco model=\"gf_scene\">\n  <include file=\"" + w + "\"/>\n  <include file=\"" + r +
         "\"/>\n</mujoco>\n";
}

}  // namespace

ModelPtr loadScene(const std::string& world_path, const std::string& robot_path) {
  const fs::path world = requireFile(world_path, "world");
  const fs::path robot = requireFile(robot_path, "robot");
  const std::string xml = wrapperXml(world, robot);
  const std::string name = "__gf_scene_wrapper.xml";
  const fs::path virtual_path = world.parent_path() / name;

  VfsPtr vfs = makeVfs();
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("sim: cannot create the scene wrapper in MuJoCo's VFS");
  }
  const int id = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[id], xml.data(), xml.size());

  char err[2048] = "";
  ModelPtr m(mj_loadXML(virtual_path.c_str(), vfs.get(), err, sizeof(err)));
  if (!m) {
    throw std::runtime_error("sim: cannot load scene (world " + world.string() + ", robot " +
                             robot.string() + "): " + err);
  }
  checkPhysicsOptions(m.get());
  return m;
}

void checkPhysicsOptions(const mjModel* m) {
  if (m->opt.timestep > 0.002 + 1e-12) {
    throw std::runtime_error("sim: physics timestep " + std::to_string(m->opt.timestep) +
                             " s exceeds 2 ms");
  }
  if (m->opt.integrator != mjINT_IMPLICIT) {
    throw std::runtime_error("sim: the robot needs integrator=\"implicit\"");
  }
}

}  // namespace gf::sim
