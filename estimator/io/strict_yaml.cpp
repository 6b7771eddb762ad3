#include "estimator/io/strict_yaml.hpp"

#include <fstream>
#include <sstream>

namespace gf {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file + ": ";
  return file + ":" + std::to_string(m.line + 1) + ": ";
}

namespace {

/// Every map key in the tree must be a scalar (options are named by strings): a sequence or
/// map used as a key ("? [a, b]: 1") is rejected here, before any reader converts keys.
void checkScalarKeys(const YAML::Node& n, const std::string& file) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) throw InputError(where(file, kv.first) + "expected a string key");
      checkScalarKeys(kv.second, file);
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n) checkScalarKeys(e, file);
  }
}

}  // namespace

YAML::Node loadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  YAML::Node n;
  try {
    n = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": YAML error: " + e.msg);
  }
  if (!n.IsMap()) throw InputError(path + ":1: expected a YAML map at the top level");
  checkScalarKeys(n, path);
  return n;
}

namespace {

/// One path segment: "name" or "name[i]" (index into a sequence).
struct PathKey {
  std::string name;
  long index = -1;  // -1: no index
};

PathKey parsePathKey(const std::string& k, const std::string& assignment) {
  PathKey pk;
  const auto lb = k.find('[');
  if (lb == std::string::npos) {
    pk.name = k;
    return pk;
  }
  const std::string idx = k.substr(lb + 1, k.size() - lb - 2);
  const bool digits = !idx.empty() && idx.size() < 6 &&
                      idx.find_first_not_of("0123456789") == std::string::npos;
  if (lb == 0 || k.back() != ']' || !digits)
    throw InputError("--set '" + assignment + "': key '" + k + "': expected name or name[index]");
  pk.name = k.substr(0, lb);
  pk.index = std::stol(idx);
  return pk;
}

/// The child node for one segment; creates a missing map child (never a missing list element).
YAML::Node childFor(YAML::Node& cur, const PathKey& k, bool last, const std::string& assignment) {
  if (k.index < 0) {
    if (!last && cur[k.name] && !cur[k.name].IsMap())
      throw InputError("--set '" + assignment + "': '" + k.name + "' is not a map");
    if (!last && !cur[k.name]) cur[k.name] = YAML::Node(YAML::NodeType::Map);
    return cur[k.name];
  }
  YAML::Node seq = cur[k.name];
  if (!seq || !seq.IsSequence())
    throw InputError("--set '" + assignment + "': '" + k.name + "' is not a list");
  if (k.index >= static_cast<long>(seq.size()))
    throw InputError("--set '" + assignment + "': '" + k.name + "' has " + std::to_string(seq.size()) +
                     " entries, no index " + std::to_string(k.index));
  YAML::Node elem = seq[static_cast<std::size_t>(k.index)];
  if (!last && !elem.IsMap())
    throw InputError("--set '" + assignment + "': '" + k.name + "[" + std::to_string(k.index) + "]' is not a map");
  return elem;
}

}  // namespace

void applyOverride(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::vector<PathKey> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw InputError("--set '" + assignment + "': empty key in path");
    keys.push_back(parsePathKey(k, assignment));
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set '" + assignment + "': value is not valid YAML: " + e.msg);
  }
  checkScalarKeys(parsed, "--set '" + assignment + "'");
  // yaml-cpp nodes are handles: walk with reset() so we never assign through a shared handle.
  YAML::Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = childFor(cur, keys[i], false, assignment);
    cur.reset(next);
  }
  const PathKey& last = keys.back();
  if (last.index < 0) {
    cur[last.name] = parsed;
  } else {
    YAML::Node elem = childFor(cur, last, true, assignment);
    elem = parsed;
  }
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

bool StrictMap::getStrings(const std::string& key, std::vector<std::string>& out) {
  if (!has(key)) return false;
  const YAML::Node l = raw(key);
  const std::string what = "key '" + keyPath(key) + "': expected a list of strings";
  if (!l.IsSequence()) fail(l, what);
  out.clear();
  for (const auto& n : l) out.push_back(text(n, what));
  return true;
}

std::string StrictMap::text(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what);
  return n.Scalar();
}

void StrictMap::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = text(kv.first, "a plain key in '" + (path_.empty() ? file_ : path_) + "'");
    if (!used_.count(k)) fail(kv.first, "unknown key '" + keyPath(k) + "'");
  }
}

}  // namespace gf
