// gnss_degraded / gnss_recovered state (#8): below a standalone fix for longer than after_s.
#include "estimator/gnss_fusion/degraded_monitor.hpp"

#include <gtest/gtest.h>

namespace gf::gnss_fusion {
namespace {

TimeNs s(double t) { return static_cast<TimeNs>(t * 1e9); }

TEST(DegradedMonitor, FewerThanAFixForLongerThanAfterSIsDegradedAndAFixRecovers) {
  DegradedMonitor m(4, 1.5);
  for (int k = 0; k <= 5; ++k) {  // 1 Hz, 9 usable
    m.addEpoch(s(k), 9, 9);
    EXPECT_FALSE(m.check(s(k) + s(0.05)).has_value()) << k;
  }
  m.addEpoch(s(6), 3, 3);  // entering: 3 left (still fused, no fix)
  EXPECT_FALSE(m.check(s(6.05)).has_value());
  EXPECT_FALSE(m.check(s(6.45)).has_value());  // 1.45 s since the fix at 5 s
  const auto d = m.check(s(6.55));
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->degraded);
  EXPECT_NEAR(d->since_s, 1.55, 1e-9);
  EXPECT_EQ(d->usable, 3);
  EXPECT_EQ(d->available, 3);
  EXPECT_TRUE(m.degraded());
  m.addEpoch(s(7), 0, 0);
  EXPECT_FALSE(m.check(s(7.5)).has_value());  // still degraded: no new event
  m.addEpoch(s(8), 5, 0);  // back in view, fresh locks: available, not yet in the factors
  const auto r = m.check(s(8.05));
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->degraded);
  EXPECT_EQ(r->available, 5);
  EXPECT_EQ(r->usable, 0);
}

TEST(DegradedMonitor, AcquisitionAtStartIsNotDegraded) {
  DegradedMonitor m(4, 1.5);
  for (int k = 0; k < 5; ++k) {  // 9 satellites tracked, none usable yet (tracked-epochs screen)
    m.addEpoch(s(k), 9, 0);
    EXPECT_FALSE(m.check(s(k) + s(0.9)).has_value()) << k;
  }
  m.addEpoch(s(5), 9, 9);
  EXPECT_FALSE(m.check(s(5.9)).has_value());
  EXPECT_FALSE(m.degraded());
}

TEST(DegradedMonitor, StartingWithoutSatellitesIsDegradedAfterTheGracePeriod) {
  DegradedMonitor m(4, 1.5);
  m.addEpoch(s(0), 3, 2);
  EXPECT_FALSE(m.check(s(0.5)).has_value());
  m.addEpoch(s(1), 2, 2);
  EXPECT_FALSE(m.check(s(1.9)).has_value());  // 1.4 s since the first check
  const auto d = m.check(s(2.1));
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->degraded);
  EXPECT_EQ(d->usable, 2);
}

TEST(DegradedMonitor, MinSatsOneMeansNoSatelliteAtAll) {
  DegradedMonitor m(1, 1.5);
  m.addEpoch(s(0), 5, 5);
  EXPECT_FALSE(m.check(s(0.1)).has_value());
  m.addEpoch(s(1), 1, 1);
  EXPECT_FALSE(m.check(s(2.4)).has_value());  // one satellite keeps it available
  m.addEpoch(s(2), 0, 0);
  m.addEpoch(s(3), 0, 0);
  const auto d = m.check(s(3.1));
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->since_s, 2.1, 1e-9);
}

}  // namespace
}  // namespace gf::gnss_fusion
