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
std::string wrapperXml(const fs::path& world, const fs::path& robot,
                       const std::vector<std::string>& extra_names) {
  const fs::path dir = world.parent_path();
  const std::string w = world.filename().string();
  const std::string r = fs::relative(robot, dir).generic_string();
  std::string xml = "<mujoco model=\"gf_scene\">\n  <include file=\"" + w +
                    "\"/>\n  <include file=\"" + r + "\"/>\n";
  for (const std::string& e : extra_names) xml += "  <include file=\"" + e + "\"/>\n";
  return xml + "</mujoco>\n";
}

// Adds one in-memory file to the VFS.
void addVfsFile(mjVFS* vfs, const std::string& name, const std::string& text) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(text.size())) != 0) {
    throw std::runtime_error("sim: cannot create " + name + " in MuJoCo's VFS");
  }
  const int id = mj_findFileVFS(vfs, name.c_str());
  std::memcpy(vfs->filedata[id], text.data(), text.size());
}

}  // namespace

ModelPtr loadScene(const std::string& world_path, const std::string& robot_path) {
  return loadScene(world_path, robot_path, {});
}

ModelPtr loadScene(const std::string& world_path, const std::string& robot_path,
                   const std::vector<std::string>& extra_mjcf) {
  const fs::path world = requireFile(world_path, "world");
  const fs::path robot = requireFile(robot_path, "robot");
  std::vector<std::string> extra_names;
  for (std::size_t k = 0; k < extra_mjcf.size(); ++k) {
    extra_names.push_back("__gf_scene_extra_" + std::to_string(k) + ".xml");
  }
  const std::string xml = wrapperXml(world, robot, extra_names);
  const std::string name = "__gf_scene_wrapper.xml";
  const fs::path virtual_path = world.parent_path() / name;

  VfsPtr vfs = makeVfs();
  addVfsFile(vfs.get(), name, xml);
  for (std::size_t k = 0; k < extra_mjcf.size(); ++k) {
    addVfsFile(vfs.get(), extra_names[k], extra_mjcf[k]);
  }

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
