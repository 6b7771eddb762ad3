// GNSS time scales. Internally every GNSS time is "GPS seconds": seconds of GPS time since the
// GPS epoch 1980-01-06 00:00:00 (week-continuous, no wrap). Galileo system time equals GPS time
// (same week numbering in RINEX); BeiDou time is GPS time - 14 s (BDT week = GPS week - 1356).
// UTC = GPS time - leap seconds (18 s since 2017-01-01).
#pragma once

namespace gf::gnss {

constexpr double kSecondsPerWeek = 604800.0;
constexpr double kSecondsPerDay = 86400.0;
constexpr double kBdtMinusGpsS = -14.0;  // BDT = GPST - 14 s
constexpr int kBdtWeekOffset = 1356;     // GPS week of the BDT epoch (2006-01-01)

/// Calendar date and time of day in some time scale (no time zone).
struct CalendarTime {
  int year = 1980;
  int month = 1;   // 1..12
  int day = 6;     // 1..31
  int hour = 0;    // 0..23
  int minute = 0;  // 0..59
  double second = 0.0;  // 0..60 (60 only during a UTC leap second)
};

/// GPS week number (continuous, not modulo 1024) and time of week.
struct WeekTow {
  int week = 0;
  double tow_s = 0.0;  // s, [0, 604800)
};

/// Seconds since 1980-01-06 00:00:00 of a calendar time read in the same scale (no leap
/// seconds are applied: use it for GPS/Galileo/QZSS/BeiDou-calendar epochs).
double calendarToGpsSeconds(const CalendarTime& c);
/// Inverse of calendarToGpsSeconds.
CalendarTime gpsSecondsToCalendar(double gps_s);

WeekTow toWeekTow(double gps_s);
double fromWeekTow(int week, double tow_s);

/// GPS - UTC in whole seconds at a UTC calendar time (table of IERS leap seconds since 1980;
/// 18 from 2017-01-01).
int leapSecondsAtUtc(const CalendarTime& utc);
/// GPS - UTC at a GPS time.
int leapSecondsAtGps(double gps_s);

double utcToGpsSeconds(const CalendarTime& utc);
CalendarTime gpsSecondsToUtc(double gps_s);

/// Day of year (1..366) of a calendar date.
int dayOfYear(int year, int month, int day);

}  // namespace gf::gnss
