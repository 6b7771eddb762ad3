// MuJoCo's silent warnings become exceptions naming the warning.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sim/world/scene_loader.hpp"
#include "sim/world/warning_monitor.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

TEST(WarningMonitor, BadControlThrowsNamingTheWarning) {
  ModelPtr m = loadScene(test::assetPath("worlds/flat.xml"), test::assetPath("robot/robot.xml"));
  DataPtr d(mj_makeData(m.get()));
  WarningMonitor mon;
  mon.reset(d.get());
  mj_step(m.get(), d.get());
  EXPECT_NO_THROW(mon.check(d.get(), 0.0));
  d->ctrl[0] = std::numeric_limits<double>::quiet_NaN();
  mj_step(m.get(), d.get());
  try {
    mon.check(d.get(), 0.002);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("BADCTRL"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(mon.check(d.get(), 0.002));  // reported once
}

TEST(WarningMonitor, NamesEveryWarning) {
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_STRNE(WarningMonitor::name(i), "UNKNOWN");
}

}  // namespace
}  // namespace gf::sim
