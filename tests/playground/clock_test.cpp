// The headless clock: --date parsing and calendar arithmetic behind iDate, and the frame times.
#include "playground/headless_clock.h"

#include <gtest/gtest.h>

namespace rtr::test {
namespace {

using namespace playground;

TEST(HeadlessClock, ParsesDatesWithAndWithoutTime) {
  auto a = parseDate("2024-02-29");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->year, 2024);
  EXPECT_EQ(a->month, 2);
  EXPECT_EQ(a->day, 29);
  EXPECT_EQ(a->seconds, 0.0);
  auto b = parseDate("1999-12-31T23:59:30.5");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->seconds, 23 * 3600 + 59 * 60 + 30.5);
  auto c = parseDate("2001-07-04 08:15");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->seconds, 8 * 3600 + 15 * 60);
}

TEST(HeadlessClock, RefusesImpossibleDatesWithOneLine) {
  for (const char* bad : {"2023-02-29", "2024-13-01", "2024-00-10", "2024-01-01T24:00", "2024-01-01T10:00:60",
                          "2024-1-1", "yesterday", "2024-01-01T10:00:05x", ""}) {
    auto r = parseDate(bad);
    EXPECT_FALSE(r.ok()) << bad;
    if (!r.ok()) {
      EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
      EXPECT_EQ(r.error().message.rfind("--date ", 0), 0u) << r.error().message;
    }
  }
}

TEST(HeadlessClock, AdvanceCrossesMidnightsMonthsAndLeapDays) {
  CalendarDate d = advance({2024, 2, 28, 86000.0}, 400.0 + 86400.0); // past Feb 29 into March 1
  EXPECT_EQ(d.year, 2024);
  EXPECT_EQ(d.month, 3);
  EXPECT_EQ(d.day, 1);
  EXPECT_EQ(d.seconds, 0.0);
  CalendarDate back = advance({2000, 1, 1, 10.0}, -20.0);
  EXPECT_EQ(back.year, 1999);
  EXPECT_EQ(back.month, 12);
  EXPECT_EQ(back.day, 31);
  EXPECT_EQ(back.seconds, 86390.0);
  const glm::vec4 v = iDate({2024, 12, 25, 3600.0});
  EXPECT_EQ(v, glm::vec4(2024, 11, 25, 3600)); // month from 0
}

TEST(HeadlessClock, FrameInputsFollowTheFormulas) {
  HeadlessClock c;
  c.width = 320;
  c.height = 180;
  c.startTime = 10.0;
  c.fps = 30.0;
  c.frames = 100;
  const ShadertoyInputs in = inputsForFrame(c, 45);
  EXPECT_EQ(in.resolution, glm::vec3(320, 180, 1));
  EXPECT_EQ(in.time, 11.5f);
  EXPECT_EQ(in.frame, 45);
  EXPECT_EQ(in.timeDelta, float(1.0 / 30.0));
  EXPECT_EQ(in.frameRate, 30.0f);
  EXPECT_EQ(in.sampleRate, 44100.0f);
  EXPECT_EQ(in.date, glm::vec4(2000, 0, 1, 11.5f));
}

TEST(HeadlessClock, ChecksItsFields) {
  HeadlessClock c;
  EXPECT_TRUE(check(c).ok());
  c.frames = 0;
  EXPECT_FALSE(check(c).ok());
  c = {};
  c.fps = 0;
  EXPECT_FALSE(check(c).ok());
  c = {};
  c.width = -1;
  EXPECT_FALSE(check(c).ok());
}

TEST(HeadlessClock, BlockMatchesStd140Offsets) {
  ShadertoyInputs in;
  in.channelTime[2] = 7.0f;
  in.channelResolution[3] = {1, 2, 3};
  const ShadertoyBlock b = packBlock(in);
  EXPECT_EQ(b.channelTime[2][0], 7.0f);
  EXPECT_EQ(b.channelResolution[3][2], 3.0f);
  EXPECT_EQ(b.resolution[2], 1.0f);
}

} // namespace
} // namespace rtr::test
