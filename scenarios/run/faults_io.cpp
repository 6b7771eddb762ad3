#include <fstream>

#include <nlohmann/json.hpp>

#include "estimator/io/atomic_file.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "scenarios/run/source.hpp"

namespace gf {

void writeFaultsJsonl(const std::string& path, const std::vector<sim::FaultEvent>& faults) {
  writeFileAtomically(path, [&](std::ostream& o) {
    for (const auto& f : faults)
      o << nlohmann::json{{"type", f.type}, {"start", f.start_s}, {"end", f.end_s}}.dump() << "\n";
  });
}

std::vector<sim::FaultEvent> readFaultsJsonl(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::vector<sim::FaultEvent> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      out.push_back({j.at("type").get<std::string>(), j.at("start").get<double>(), j.at("end").get<double>()});
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ":" + std::to_string(n) +
                       ": expected {\"type\": string, \"start\": s, \"end\": s}: " + e.what());
    }
  }
  return out;
}

}  // namespace gf
