#include "playground/headless_clock.h"

#include <cmath>
#include <cstdio>

namespace rtr::playground {
namespace {

// Days since 1970-01-01 of a proleptic Gregorian date and back (H. Hinnant's civil-calendar algorithms).
long long daysFromCivil(int y, int m, int d) {
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = unsigned(y - era * 400);
  const unsigned doy = (153 * unsigned(m + (m > 2 ? -3 : 9)) + 2) / 5 + unsigned(d) - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + (long long)doe - 719468;
}

void civilFromDays(long long z, int& y, int& m, int& d) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = unsigned(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = int(doy - (153 * mp + 2) / 5 + 1);
  m = int(mp < 10 ? mp + 3 : mp - 9);
  y = int(yoe + era * 400) + (m <= 2);
}

int daysInMonth(int y, int m) {
  static const int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  return m == 2 && leap ? 29 : kDays[m - 1];
}

} // namespace

Result<CalendarDate> parseDate(const std::string& text) {
  const std::string usage = "--date " + text + ": expected YYYY-MM-DD[THH:MM[:SS]]";
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, n = 0;
  double s = 0.0;
  char sep = 0;
  const char* c = text.c_str();
  if (std::sscanf(c, "%4d-%2d-%2d%n", &y, &mo, &d, &n) != 3 || n != 10) return makeError(usage);
  if (text.size() > 10) {
    int n2 = 0, n3 = 0;
    if (std::sscanf(c + 10, "%c%2d:%2d%n", &sep, &h, &mi, &n2) != 3 || (sep != 'T' && sep != ' ') || n2 != 6)
      return makeError(usage);
    if (text.size() > 16) {
      if (std::sscanf(c + 16, ":%lf%n", &s, &n3) != 1 || size_t(16 + n3) != text.size() || text[17] == '-' ||
          text[17] == '+')
        return makeError(usage);
    }
  }
  if (mo < 1 || mo > 12) return makeError(usage + " (month " + std::to_string(mo) + " is not 1..12)");
  if (d < 1 || d > daysInMonth(y, mo))
    return makeError(usage + " (day " + std::to_string(d) + " is not in that month)");
  if (h > 23 || mi > 59 || !(s >= 0.0 && s < 60.0)) return makeError(usage + " (no such time of day)");
  return CalendarDate{y, mo, d, h * 3600.0 + mi * 60.0 + s};
}

CalendarDate advance(const CalendarDate& date, double seconds) {
  const double total = date.seconds + seconds;
  const double dayShift = std::floor(total / 86400.0);
  CalendarDate out;
  out.seconds = total - dayShift * 86400.0;
  if (out.seconds >= 86400.0) out.seconds = 0.0; // guard against rounding right below a midnight
  civilFromDays(daysFromCivil(date.year, date.month, date.day) + (long long)dayShift, out.year, out.month,
                out.day);
  return out;
}

glm::vec4 iDate(const CalendarDate& date) {
  return {float(date.year), float(date.month - 1), float(date.day), float(date.seconds)};
}

Result<void> check(const HeadlessClock& clock) {
  if (clock.width <= 0 || clock.height <= 0)
    return makeError("--width/--height must be positive (got " + std::to_string(clock.width) + "x" +
                     std::to_string(clock.height) + ")");
  if (clock.frames < 1 || clock.frames > 1000000)
    return makeError("--frames " + std::to_string(clock.frames) + ": expected 1..1000000");
  if (!std::isfinite(clock.fps) || clock.fps <= 0.0) return makeError("--fps must be a positive number");
  if (!std::isfinite(clock.startTime)) return makeError("--time must be a finite number of seconds");
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(clock.mouse[i])) return makeError("--mouse must hold four finite numbers");
  return {};
}

ShadertoyInputs inputsForFrame(const HeadlessClock& clock, int i) {
  ShadertoyInputs in;
  const double t = clock.startTime + double(i) / clock.fps;
  in.resolution = {float(clock.width), float(clock.height), 1.0f};
  in.time = float(t);
  in.timeDelta = float(1.0 / clock.fps);
  in.frameRate = float(clock.fps);
  in.frame = i;
  in.mouse = clock.mouse;
  in.date = iDate(advance(clock.date, t));
  return in;
}

} // namespace rtr::playground
