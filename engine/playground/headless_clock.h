#pragma once
// The inputs of each headless frame: frames 0..N-1 at iTime = T + i/F, iFrame = i, iTimeDelta = 1/F,
// iFrameRate = F, iMouse as given. Nothing depends on the wall clock, so two runs give the same bytes.
//
// iDate: Shadertoy's is the viewer's local wall-clock date. Headless mode takes a fixed start date instead
// (--date, or kDefaultDate when absent: 2000-01-01 00:00:00) and advances it with iTime, so a clock shader
// still ticks from frame to frame and the output stays deterministic. No time zones or leap seconds: the
// date is a proleptic Gregorian calendar date and a time of day, as iDate shows them.
#include "core/result.h"
#include "playground/shadertoy_uniforms.h"

#include <string>

namespace rtr::playground {

struct CalendarDate {
  int year = 2000, month = 1, day = 1; // month 1..12 here (iDate.y counts from 0)
  double seconds = 0.0;                // since midnight, [0, 86400)
};
inline constexpr CalendarDate kDefaultDate{};

// "YYYY-MM-DD", "YYYY-MM-DDTHH:MM" or "YYYY-MM-DDTHH:MM:SS[.fff]" (a space may replace the T).
// Error: "--date TEXT: expected YYYY-MM-DD[THH:MM[:SS]]" or a word on the impossible field.
Result<CalendarDate> parseDate(const std::string& text);
// `date` moved forward (or back) by `seconds`, across midnights, month and year ends.
CalendarDate advance(const CalendarDate& date, double seconds);
// (year, month - 1, day, seconds since midnight) as iDate holds it.
glm::vec4 iDate(const CalendarDate& date);

struct HeadlessClock {
  int width = 800, height = 450; // Shadertoy's default viewport in its editor page
  double startTime = 0.0;        // T
  int frames = 1;                // N
  double fps = 60.0;             // F
  glm::vec4 mouse{0.0f};         // x, y, cx, cy (pixels, Shadertoy's bottom-left origin and sign rules)
  CalendarDate date = kDefaultDate;
};

// One line naming the bad field, or nothing.
Result<void> check(const HeadlessClock& clock);
// The uniforms of frame i (0 <= i < frames). Times are computed in double and rounded once to float.
ShadertoyInputs inputsForFrame(const HeadlessClock& clock, int i);

} // namespace rtr::playground
