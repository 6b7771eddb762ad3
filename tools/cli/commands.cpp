#include "tools/cli/commands.hpp"

#include <map>

namespace gf::cli {
namespace {
std::map<std::string, CommandSetup>& registry() {
  static std::map<std::string, CommandSetup> r;
  return r;
}
}  // namespace

bool addCommand(const std::string& name, CommandSetup setup) {
  registry()[name] = std::move(setup);
  return true;
}

void registerAll(CLI::App& app, int& rc) {
  for (auto& [name, setup] : registry()) setup(app, rc);
}

}  // namespace gf::cli
