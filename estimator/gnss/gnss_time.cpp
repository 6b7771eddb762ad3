#include "estimator/gnss/gnss_time.hpp"

#include <array>
#include <cmath>

namespace gf::gnss {
namespace {

// Days since 1970-01-01 of a proleptic Gregorian date (civil-from-days algorithm, era based).
long daysFromCivil(int y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;                                    // [0, 399]
  const long doy = (153L * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;  // [0, 365]
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;            // [0, 146096]
  return era * 146097 + doe - 719468;
}

void civilFromDays(long z, int& y, int& m, int& d) {
  z += 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const long doe = z - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (m <= 2 ? 1 : 0));
}

const long kGpsEpochDays = daysFromCivil(1980, 1, 6);

struct LeapEntry {
  int year, month;  // leap second inserted just before the first day of this month (UTC)
  int gps_minus_utc;
};
// IERS Bulletin C history since the GPS epoch.
constexpr std::array<LeapEntry, 18> kLeaps = {{{1981, 7, 1}, {1982, 7, 2}, {1983, 7, 3},
    {1985, 7, 4}, {1988, 1, 5}, {1990, 1, 6}, {1991, 1, 7}, {1992, 7, 8}, {1993, 7, 9},
    {1994, 7, 10}, {1996, 1, 11}, {1997, 7, 12}, {1999, 1, 13}, {2006, 1, 14}, {2009, 1, 15},
    {2012, 7, 16}, {2015, 7, 17}, {2017, 1, 18}}};

}  // namespace

double calendarToGpsSeconds(const CalendarTime& c) {
  const long days = daysFromCivil(c.year, c.month, c.day) - kGpsEpochDays;
  return static_cast<double>(days) * kSecondsPerDay + c.hour * 3600.0 + c.minute * 60.0 + c.second;
}

CalendarTime gpsSecondsToCalendar(double gps_s) {
  const double days_f = std::floor(gps_s / kSecondsPerDay);
  double sod = gps_s - days_f * kSecondsPerDay;
  CalendarTime c;
  civilFromDays(static_cast<long>(days_f) + kGpsEpochDays, c.year, c.month, c.day);
  c.hour = static_cast<int>(sod / 3600.0);
  sod -= c.hour * 3600.0;
  c.minute = static_cast<int>(sod / 60.0);
  c.second = sod - c.minute * 60.0;
  return c;
}

WeekTow toWeekTow(double gps_s) {
  WeekTow w;
  w.week = static_cast<int>(std::floor(gps_s / kSecondsPerWeek));
  w.tow_s = gps_s - w.week * kSecondsPerWeek;
  return w;
}

double fromWeekTow(int week, double tow_s) { return week * kSecondsPerWeek + tow_s; }

int leapSecondsAtUtc(const CalendarTime& utc) {
  int leap = 0;
  for (const auto& e : kLeaps)
    if (utc.year > e.year || (utc.year == e.year && utc.month >= e.month)) leap = e.gps_minus_utc;
  return leap;
}

int leapSecondsAtGps(double gps_s) {
  int leap = 0;
  for (const auto& e : kLeaps) {
    const double step_gps = calendarToGpsSeconds({e.year, e.month, 1, 0, 0, 0.0}) + e.gps_minus_utc;
    if (gps_s >= step_gps) leap = e.gps_minus_utc;
  }
  return leap;
}

double utcToGpsSeconds(const CalendarTime& utc) {
  return calendarToGpsSeconds(utc) + leapSecondsAtUtc(utc);
}

CalendarTime gpsSecondsToUtc(double gps_s) {
  return gpsSecondsToCalendar(gps_s - leapSecondsAtGps(gps_s));
}

int dayOfYear(int year, int month, int day) {
  return static_cast<int>(daysFromCivil(year, month, day) - daysFromCivil(year, 1, 1)) + 1;
}

}  // namespace gf::gnss
