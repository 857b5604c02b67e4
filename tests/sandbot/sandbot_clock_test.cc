// Unit tests of the Buehler clock (apps/sandbot/sandbot_clock.h): stance and fast phases,
// continuity, monotonic angle, period, tripod phase shift, parameter validation.

#include "apps/sandbot/sandbot_clock.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace terradyn::sandbot {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;

std::vector<ClockParams> Cases() {
  std::vector<ClockParams> cases;
  for (double sweep : {0.3, 1.0, 2.5, 5.5}) {
    for (double duty : {0.2, 0.5, 0.8}) {
      for (double offset : {-0.4, 0.0, 0.7}) {
        for (double omega : {4.0, 16.0, 28.0}) cases.push_back({sweep, duty, offset, omega});
      }
    }
  }
  return cases;
}

TEST(SandbotClock, StanceSweepsTheSetAngleAboutTheOffsetInTheDutyFraction) {
  for (const ClockParams& p : Cases()) {
    const BuehlerClock c(p, 0.0);
    const double T = c.period();
    EXPECT_NEAR(T, kTwoPi / p.omega, 1e-15);
    EXPECT_NEAR(c.Angle(0), p.offset - p.stance_sweep / 2, 1e-12);
    EXPECT_TRUE(c.InStance(0));
    EXPECT_NEAR(c.Angle(p.duty * T), p.offset + p.stance_sweep / 2, 1e-9);
    EXPECT_FALSE(c.InStance(p.duty * T * (1 + 1e-9)));
    EXPECT_TRUE(c.InStance(p.duty * T * (1 - 1e-9)));
    // The rates integrate to the two sweeps, and the fast one is the faster whenever the stance
    // sweep's share of the turn is below its share of the time.
    EXPECT_NEAR(c.stance_rate() * p.duty * T, p.stance_sweep, 1e-12);
    EXPECT_NEAR(c.fast_rate() * (1 - p.duty) * T, kTwoPi - p.stance_sweep, 1e-12);
    EXPECT_EQ(c.Rate(0.1 * p.duty * T), c.stance_rate());
    EXPECT_EQ(c.Rate((p.duty + 0.1 * (1 - p.duty)) * T), c.fast_rate());
  }
}

TEST(SandbotClock, AngleIsContinuousAndStrictlyIncreasing) {
  for (const ClockParams& p : Cases()) {
    const BuehlerClock c(p, 0.0);
    const double T = c.period(), h = T * 1e-4;
    const double max_rate = std::max(c.stance_rate(), c.fast_rate());
    double prev = c.Angle(0);
    for (int i = 1; i <= 30000; ++i) {  // three periods
      const double a = c.Angle(i * h);
      ASSERT_GT(a, prev) << "t = " << i * h;
      ASSERT_LE(a - prev, max_rate * h * (1 + 1e-9) + 1e-12) << "jump at t = " << i * h;
      prev = a;
    }
    // At the phase boundaries the two one-sided limits agree.
    for (double edge : {p.duty * T, T, T + p.duty * T, 2 * T}) {
      const double e = 1e-9 * T;
      EXPECT_NEAR(c.Angle(edge - e), c.Angle(edge + e), max_rate * 2 * e + 1e-9) << edge;
    }
  }
}

TEST(SandbotClock, OneTurnPerPeriod) {
  for (const ClockParams& p : Cases()) {
    const BuehlerClock c(p, 0.0);
    const double T = c.period();
    for (int i = 0; i < 200; ++i) {
      const double t = 0.0137 * i * T;
      EXPECT_NEAR(c.Angle(t + T), c.Angle(t) + kTwoPi, 1e-9) << t;
      EXPECT_NEAR(c.Angle(t + 5 * T), c.Angle(t) + 5 * kTwoPi, 1e-9) << t;
      EXPECT_EQ(c.InStance(t + 0.0001 * T), c.InStance(t + T + 0.0001 * T)) << t;
    }
  }
}

TEST(SandbotClock, TripodBRunsHalfAPeriodBehindTripodA) {
  for (const ClockParams& p : Cases()) {
    const BuehlerClock a(p, 0.0), b(p, 0.5);
    const double T = a.period();
    for (int i = 0; i < 100; ++i) {
      const double t = 0.031 * i * T;
      EXPECT_NEAR(b.Angle(t), a.Angle(t + T / 2), 1e-9) << t;
    }
    // Duty 0.5: one tripod starts its stance as the other starts its fast phase.
    if (p.duty == 0.5) {
      EXPECT_TRUE(a.InStance(0.01 * T));
      EXPECT_FALSE(b.InStance(0.01 * T));
      EXPECT_FALSE(a.InStance(0.51 * T));
      EXPECT_TRUE(b.InStance(0.51 * T));
    }
  }
}

TEST(SandbotClock, LongTimesStayAccurate) {
  const ClockParams p{1.0, 0.5, 0.0, 16.0};
  const BuehlerClock c(p, 0.0);
  const double T = c.period();
  const double t = 1e5 * T + 0.25 * T;  // 100,000 turns in
  EXPECT_NEAR(c.Angle(t), 1e5 * kTwoPi + c.Angle(0.25 * T), 1e-6);
}

TEST(SandbotClock, ValidationNamesTheBadParameter) {
  EXPECT_EQ(ValidateClock({1.0, 0.5, 0.0, 16.0}), "");
  EXPECT_NE(ValidateClock({0.0, 0.5, 0.0, 16.0}).find("stance sweep"), std::string::npos);
  EXPECT_NE(ValidateClock({kTwoPi, 0.5, 0.0, 16.0}).find("stance sweep"), std::string::npos);
  EXPECT_NE(ValidateClock({1.0, 0.0, 0.0, 16.0}).find("duty"), std::string::npos);
  EXPECT_NE(ValidateClock({1.0, 1.0, 0.0, 16.0}).find("duty"), std::string::npos);
  EXPECT_NE(ValidateClock({1.0, 0.5, NAN, 16.0}).find("offset"), std::string::npos);
  EXPECT_NE(ValidateClock({1.0, 0.5, 0.0, 0.0}).find("omega"), std::string::npos);
  EXPECT_NE(ValidateClock({1.0, 0.5, 0.0, -3.0}).find("omega"), std::string::npos);
}

}  // namespace
}  // namespace terradyn::sandbot
