#include <gtest/gtest.h>

#include "estimator/gnss/gnss_time.hpp"

namespace gf::gnss {
namespace {

TEST(GnssTime, EpochIsZero) {
  EXPECT_DOUBLE_EQ(calendarToGpsSeconds({1980, 1, 6, 0, 0, 0.0}), 0.0);
  const WeekTow w = toWeekTow(0.0);
  EXPECT_EQ(w.week, 0);
  EXPECT_DOUBLE_EQ(w.tow_s, 0.0);
}

TEST(GnssTime, KnownWeekAndTow) {
  // 2021-03-19 12:00:00 GPST is GPS week 2149, Friday noon: 5 * 86400 + 43200 = 475200 s.
  const double t = calendarToGpsSeconds({2021, 3, 19, 12, 0, 0.0});
  const WeekTow w = toWeekTow(t);
  EXPECT_EQ(w.week, 2149);
  EXPECT_DOUBLE_EQ(w.tow_s, 475200.0);
  EXPECT_DOUBLE_EQ(fromWeekTow(2149, 475200.0), t);
  // Week 1024 rollover: 1999-08-22 00:00:00 GPST; week 2048: 2019-04-07.
  EXPECT_EQ(toWeekTow(calendarToGpsSeconds({1999, 8, 22, 0, 0, 0.0})).week, 1024);
  EXPECT_EQ(toWeekTow(calendarToGpsSeconds({2019, 4, 7, 0, 0, 0.0})).week, 2048);
  EXPECT_DOUBLE_EQ(toWeekTow(calendarToGpsSeconds({2019, 4, 7, 0, 0, 0.0})).tow_s, 0.0);
}

TEST(GnssTime, CalendarRoundTrip) {
  for (double t : {0.0, 1.0e9 + 0.25, 1300000000.5, 2.0e9 - 1.0}) {
    const CalendarTime c = gpsSecondsToCalendar(t);
    EXPECT_NEAR(calendarToGpsSeconds(c), t, 1e-6);
  }
  const CalendarTime c = gpsSecondsToCalendar(calendarToGpsSeconds({2020, 2, 29, 23, 59, 59.5}));
  EXPECT_EQ(c.year, 2020);
  EXPECT_EQ(c.month, 2);
  EXPECT_EQ(c.day, 29);
  EXPECT_EQ(c.hour, 23);
  EXPECT_EQ(c.minute, 59);
  EXPECT_NEAR(c.second, 59.5, 1e-6);
}

TEST(GnssTime, LeapSeconds) {
  EXPECT_EQ(leapSecondsAtUtc({1980, 1, 6, 0, 0, 0}), 0);
  EXPECT_EQ(leapSecondsAtUtc({2016, 12, 31, 23, 59, 59}), 17);
  EXPECT_EQ(leapSecondsAtUtc({2017, 1, 1, 0, 0, 0}), 18);
  EXPECT_EQ(leapSecondsAtUtc({2021, 3, 19, 12, 0, 0}), 18);
  EXPECT_EQ(leapSecondsAtUtc({2006, 1, 1, 0, 0, 0}), 14);
  const double gps = calendarToGpsSeconds({2021, 3, 19, 12, 0, 0.0});
  EXPECT_EQ(leapSecondsAtGps(gps), 18);
  const CalendarTime utc = gpsSecondsToUtc(gps);
  EXPECT_EQ(utc.hour, 11);
  EXPECT_EQ(utc.minute, 59);
  EXPECT_NEAR(utc.second, 42.0, 1e-9);
  EXPECT_DOUBLE_EQ(utcToGpsSeconds(utc), gps);
  // The GPS instant of the 2017 leap second: 2017-01-01 00:00:00 UTC = 00:00:18 GPST.
  const double step = calendarToGpsSeconds({2017, 1, 1, 0, 0, 18.0});
  EXPECT_EQ(leapSecondsAtGps(step - 0.5), 17);
  EXPECT_EQ(leapSecondsAtGps(step), 18);
}

TEST(GnssTime, BeidouOffsetsAndDayOfYear) {
  // BDT epoch 2006-01-01 00:00:00 UTC = GPS week 1356 (+14 s).
  const double bdt0_gps = utcToGpsSeconds({2006, 1, 1, 0, 0, 0.0});
  EXPECT_EQ(toWeekTow(bdt0_gps).week, kBdtWeekOffset);
  EXPECT_DOUBLE_EQ(toWeekTow(bdt0_gps).tow_s, -kBdtMinusGpsS);
  EXPECT_EQ(dayOfYear(2021, 3, 19), 78);  // the "078" of SEPT078M
  EXPECT_EQ(dayOfYear(2018, 7, 29), 210);
  EXPECT_EQ(dayOfYear(2020, 12, 31), 366);
}

}  // namespace
}  // namespace gf::gnss
