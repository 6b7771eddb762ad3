#include "estimator/io/strict_yaml.hpp"

#include <fstream>
#include <sstream>

namespace gf {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file + ": ";
  return file + ":" + std::to_string(m.line + 1) + ": ";
}

YAML::Node loadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  try {
    YAML::Node n = YAML::Load(in);
    if (!n.IsMap()) throw InputError(path + ":1: expected a YAML map at the top level");
    return n;
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

void applyOverride(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw InputError("--set '" + assignment + "': empty key in path");
    keys.push_back(k);
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set '" + assignment + "': value is not valid YAML: " + e.msg);
  }
  // yaml-cpp nodes are handles: walk with reset() so we never assign through a shared handle.
  YAML::Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    if (cur[keys[i]] && !cur[keys[i]].IsMap())
      throw InputError("--set '" + assignment + "': '" + keys[i] + "' is not a map");
    if (!cur[keys[i]]) cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[keys[i]];
    cur.reset(next);
  }
  cur[keys.back()] = parsed;
}

StrictMap::StrictMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap() && !node_.IsNull())
    fail(node_, (path_.empty() ? std::string("top level") : "key '" + path_ + "'") +
                    ": expected a map");
}

bool StrictMap::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

void StrictMap::fail(const YAML::Node& at, const std::string& what) const {
  throw InputError(where(file_, at.IsDefined() ? at : node_) + what);
}

void StrictMap::getInRange(const std::string& key, double& out, double lo, double hi) {
  if (!get(key, out)) return;
  if (!(out >= lo && out <= hi))
    fail(node_[key], "key '" + keyPath(key) + "': expected a number in [" + std::to_string(lo) +
                         ", " + std::to_string(hi) + "], got " + node_[key].Scalar());
}

void StrictMap::getInRange(const std::string& key, int& out, int lo, int hi) {
  if (!get(key, out)) return;
  if (out < lo || out > hi)
    fail(node_[key], "key '" + keyPath(key) + "': expected an integer in [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                         node_[key].Scalar());
}

StrictMap StrictMap::child(const std::string& key) {
  used_.insert(key);
  const YAML::Node v = has(key) ? node_[key] : YAML::Node(YAML::NodeType::Map);
  if (!v.IsMap()) fail(v, "key '" + keyPath(key) + "': expected a map");
  return StrictMap(v, file_, keyPath(key));
}

YAML::Node StrictMap::raw(const std::string& key) {
  if (!has(key)) fail(node_, "missing required key '" + keyPath(key) + "'");
  used_.insert(key);
  return node_[key];
}

std::vector<double> StrictMap::getVector(const std::string& key, std::size_t n) {
  const YAML::Node v = raw(key);
  if (!v.IsSequence() || v.size() != n)
    fail(v, "key '" + keyPath(key) + "': expected a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const auto& e : v) {
    try {
      out.push_back(e.as<double>());
    } catch (const YAML::Exception&) {
      fail(e, "key '" + keyPath(key) + "': expected a number, got '" + e.Scalar() + "'");
    }
  }
  return out;
}

void StrictMap::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!used_.count(k)) fail(kv.first, "unknown key '" + keyPath(k) + "'");
  }
}

}  // namespace gf
