// Sweep grid expansion, shards and merging (see sweep_summary.hpp).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/report/sweep_summary.hpp"

namespace gf {
namespace {

double number(const std::string& spec, const std::string& s) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v))
    throw InputError("--set '" + spec + "': '" + s + "' is not a number (range start:step:stop)");
  return v;
}

std::vector<std::string> rangeValues(const std::string& spec, const std::string& text) {
  const auto c1 = text.find(':'), c2 = text.find(':', c1 + 1);
  if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos)
    throw InputError("--set '" + spec + "': expected start:step:stop");
  const double a = number(spec, text.substr(0, c1)), st = number(spec, text.substr(c1 + 1, c2 - c1 - 1));
  const double b = number(spec, text.substr(c2 + 1));
  if (!(st > 0) || b < a) throw InputError("--set '" + spec + "': range needs step > 0 and stop >= start");
  const double count = std::floor((b - a) / st + 1e-9) + 1;
  if (count > 1000) throw InputError("--set '" + spec + "': more than 1000 values");
  std::vector<std::string> v;
  for (int k = 0; k < int(count); ++k) v.push_back(fmt::format("{:.10g}", a + k * st));
  return v;
}

std::vector<std::string> listValues(const std::string& spec, const std::string& text) {
  std::vector<std::string> values;
  std::stringstream ss(text);
  for (std::string v; std::getline(ss, v, ',');) {
    if (v.empty()) throw InputError("--set '" + spec + "': empty value");
    values.push_back(v);
  }
  if (!text.empty() && text.back() == ',') throw InputError("--set '" + spec + "': empty value");
  return values;
}

}  // namespace

std::vector<SweepCombo> expandGrid(const std::vector<std::string>& specs) {
  std::vector<SweepCombo> grid{{}};
  for (const auto& spec : specs) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw InputError("--set '" + spec + "': expected key.path=v1,v2,... or key.path=start:step:stop");
    const std::string text = spec.substr(eq + 1);
    const auto values = text.find(':') != std::string::npos && text.find(',') == std::string::npos
                            ? rangeValues(spec, text) : listValues(spec, text);
    std::vector<SweepCombo> next;
    for (const auto& combo : grid)
      for (const auto& v : values) {
        auto c = combo;
        c.emplace_back(spec.substr(0, eq), v);
        next.push_back(c);
      }
    grid = next;
  }
  return grid;
}

std::pair<int, int> parseShard(const std::string& spec) {
  const auto slash = spec.find('/');
  int i = -1, n = 0;
  try {
    std::size_t u1 = 0, u2 = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    i = std::stoi(spec.substr(0, slash), &u1);
    n = std::stoi(spec.substr(slash + 1), &u2);
    if (u1 != slash || u2 != spec.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError("--shard '" + spec + "': expected i/N with integers, e.g. 0/4");
  }
  if (n < 1 || i < 0 || i >= n) throw InputError("--shard '" + spec + "': expected 0 <= i < N");
  return {i, n};
}

std::vector<std::size_t> shardIndices(std::size_t n, int i, int count) {
  std::vector<std::size_t> idx;
  for (std::size_t k = static_cast<std::size_t>(i); k < n; k += static_cast<std::size_t>(count)) idx.push_back(k);
  return idx;
}

std::vector<SweepRun> readSweepRuns(const std::string& dir) {
  const std::string path = dir + "/sweep.json";
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (not a sweep output folder?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_array()) throw InputError(path + ": expected a list of runs");
  std::vector<SweepRun> runs;
  for (std::size_t k = 0; k < j.size(); ++k) {
    const auto& e = j[k];
    const std::string at = path + ": run " + std::to_string(k) + ": ";
    if (!e.is_object() || !e.contains("params") || !e["params"].is_array() || !e.contains("seed") ||
        !e["seed"].is_number_integer() || !e.contains("combo_index") || !e["combo_index"].is_number_unsigned())
      throw InputError(at + "expected params (list), seed and combo_index");
    SweepRun r;
    for (const auto& p : e["params"]) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
        throw InputError(at + "params entries must be [key, value] strings");
      r.params.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
    }
    r.seed = e["seed"].get<int>();
    r.combo_index = e["combo_index"].get<std::size_t>();
    r.exit_code = e.value("exit_code", 0);
    r.results = e.value("results", nlohmann::json());
    runs.push_back(r);
  }
  return runs;
}

std::vector<SweepRun> mergeSweepRuns(const std::vector<std::vector<SweepRun>>& shards) {
  std::vector<SweepRun> all;
  for (const auto& s : shards) all.insert(all.end(), s.begin(), s.end());
  std::stable_sort(all.begin(), all.end(), [](const SweepRun& a, const SweepRun& b) {
    return a.combo_index != b.combo_index ? a.combo_index < b.combo_index : a.seed < b.seed;
  });
  std::set<std::pair<std::size_t, int>> seen;
  for (const auto& r : all)
    if (!seen.insert({r.combo_index, r.seed}).second)
      throw InputError(fmt::format("sweep merge: combination {} seed {} appears in two shards", r.combo_index, r.seed));
  return all;
}

}  // namespace gf
