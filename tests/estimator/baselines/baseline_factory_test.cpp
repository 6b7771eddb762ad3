#include <gtest/gtest.h>

#include "estimator/baselines/baseline.hpp"
#include "estimator/io/strict_yaml.hpp"

using namespace gf;

TEST(BaselineFactory, MakesEveryNamedBaseline) {
  const Calibration c;
  ASSERT_EQ(baselineNames().size(), 5u);
  for (const auto& n : baselineNames()) {
    const auto b = makeBaseline(n, c);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->name(), n);
    EXPECT_TRUE(b->trajectory().empty());
  }
}

TEST(BaselineFactory, UnknownNameListsValidOnes) {
  try {
    makeBaseline("vins", Calibration());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'vins'"), std::string::npos) << msg;
    for (const auto& n : baselineNames()) EXPECT_NE(msg.find(n), std::string::npos) << msg;
  }
}
