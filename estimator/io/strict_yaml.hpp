// Strict YAML reading for options structs: every key must be known, every value of the right
// type; errors name the file, the line and the key, and what was expected.
//
//   StrictMap m(node, "office3.yaml");
//   m.get("duration", s.duration_s);     // optional: keeps the default when absent
//   m.require("world", s.world);         // required
//   StrictMap sensors = m.child("sensors");
//   m.finish();                          // throws for any key that was not read
#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace gf {

/// Bad input: the message names file, line, key and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line: " prefix for a node (line is 1-based; omitted when unknown).
std::string where(const std::string& file, const YAML::Node& node);

/// Load a YAML file; throws InputError with file:line on a syntax error or a missing file.
YAML::Node loadYamlFile(const std::string& path);

/// Apply "a.b.c=value" to a YAML tree (value parsed as YAML). Creates missing maps.
void applyOverride(YAML::Node& root, const std::string& assignment);

template <class T>
struct YamlTypeName { static const char* name() { return "a value"; } };
template <> struct YamlTypeName<double> { static const char* name() { return "a number"; } };
template <> struct YamlTypeName<int> { static const char* name() { return "an integer"; } };
template <> struct YamlTypeName<bool> { static const char* name() { return "true or false"; } };
template <> struct YamlTypeName<std::string> { static const char* name() { return "a string"; } };

class StrictMap {
 public:
  /// `path` is the dotted key path of this map inside the file, for messages ("" at top).
  StrictMap(const YAML::Node& node, std::string file, std::string path = "");

  bool has(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  std::string keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  /// Read `key` into `out` when present (keeps `out` otherwise). Throws on a wrong type.
  template <class T>
  bool get(const std::string& key, T& out) {
    if (!has(key)) return false;
    out = as<T>(key);
    return true;
  }
  template <class T>
  void require(const std::string& key, T& out) {
    if (!has(key)) fail(node_, "missing required key '" + keyPath(key) + "'");
    out = as<T>(key);
  }
  /// Read `key` and check it lies in [lo, hi].
  void getInRange(const std::string& key, double& out, double lo, double hi);
  void getInRange(const std::string& key, int& out, int lo, int hi);
  /// A nested map (must be a map). Marks the key as used.
  StrictMap child(const std::string& key);
  /// The raw node of `key` (marks it used); throws when missing.
  YAML::Node raw(const std::string& key);
  /// Fixed-size numeric list, e.g. a 3-vector.
  std::vector<double> getVector(const std::string& key, std::size_t n);
  /// A list of strings under `key` (absent: `out` kept). Throws unless a list of scalars.
  bool getStrings(const std::string& key, std::vector<std::string>& out);
  /// The text of a scalar node (a key or a list item); throws "expected `what`" otherwise.
  std::string text(const YAML::Node& n, const std::string& what) const;
  /// Throws for any key that was never read.
  void finish() const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;

 private:
  template <class T>
  T as(const std::string& key) {
    used_.insert(key);
    const YAML::Node v = node_[key];
    if (!v.IsScalar())
      fail(v, "key '" + keyPath(key) + "': expected " + YamlTypeName<T>::name());
    try {
      return v.as<T>();
    } catch (const YAML::Exception&) {
      fail(v, "key '" + keyPath(key) + "': expected " + YamlTypeName<T>::name() + ", got '" +
                  v.Scalar() + "'");
    }
  }

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace gf
