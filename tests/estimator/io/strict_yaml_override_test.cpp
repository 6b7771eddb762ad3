#include "estimator/io/strict_yaml.hpp"

#include <gtest/gtest.h>

namespace gf {
namespace {

YAML::Node doc() {
  return YAML::Load("a: {b: 1}\nfaults:\n  - {type: wheel_slip, friction: 0.3}\n  - {type: push}\nlist: [1, 2]\n");
}

std::string errorOf(const std::string& assignment) {
  YAML::Node root = doc();
  try {
    applyOverride(root, assignment);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ApplyOverride, NestedMapKeysAreCreatedOrReplaced) {
  YAML::Node root = doc();
  applyOverride(root, "a.b=2.5");
  applyOverride(root, "x.y.z=[1, 2]");
  EXPECT_DOUBLE_EQ(root["a"]["b"].as<double>(), 2.5);
  ASSERT_TRUE(root["x"]["y"]["z"].IsSequence());
  EXPECT_EQ(root["x"]["y"]["z"][1].as<int>(), 2);
}

TEST(ApplyOverride, ListIndexSelectsOneEntry) {
  YAML::Node root = doc();
  applyOverride(root, "faults[0].friction=0.1");
  applyOverride(root, "faults[1].force_n=40");
  applyOverride(root, "list[1]=7");
  EXPECT_DOUBLE_EQ(root["faults"][0]["friction"].as<double>(), 0.1);
  EXPECT_EQ(root["faults"][0]["type"].as<std::string>(), "wheel_slip");  // siblings kept
  EXPECT_DOUBLE_EQ(root["faults"][1]["force_n"].as<double>(), 40.0);
  EXPECT_EQ(root["list"][0].as<int>(), 1);
  EXPECT_EQ(root["list"][1].as<int>(), 7);
  EXPECT_EQ(root["faults"].size(), 2u);
}

TEST(ApplyOverride, BadPathsNameTheProblem) {
  EXPECT_NE(errorOf("faults[2].friction=1").find("has 2 entries, no index 2"), std::string::npos);
  EXPECT_NE(errorOf("a[0].b=1").find("'a' is not a list"), std::string::npos);
  EXPECT_NE(errorOf("faults[x].friction=1").find("expected name or name[index]"), std::string::npos);
  EXPECT_NE(errorOf("faults[0.friction=1").find("expected name or name[index]"), std::string::npos);
  EXPECT_NE(errorOf("list[0].b=1").find("'list[0]' is not a map"), std::string::npos);
  EXPECT_NE(errorOf("a.b.c=1").find("'b' is not a map"), std::string::npos);
  EXPECT_NE(errorOf("a..b=1").find("empty key"), std::string::npos);
  EXPECT_NE(errorOf("novalue").find("expected key.path=value"), std::string::npos);
}

}  // namespace
}  // namespace gf
