#include <gtest/gtest.h>

#include "crewsim/physics/boat_class.h"
#include "crewsim/util/check.h"

namespace crewsim::physics {
namespace {

TEST(BoatClass, RoundTripsEveryName) {
  for (auto name : {"1x", "2x", "4x", "2-", "4-", "4+", "8+"}) {
    EXPECT_EQ(BoatClassName(ParseBoatClass(name)), name);
  }
}

TEST(BoatClass, SeatsAndRig) {
  EXPECT_EQ(SeatCount(BoatClass::k8plus), 8);
  EXPECT_TRUE(IsCoxed(BoatClass::k8plus));
  EXPECT_FALSE(IsSculling(BoatClass::k8plus));
  EXPECT_TRUE(IsSculling(BoatClass::k4x));
  EXPECT_EQ(SeatCount(BoatClass::k1x), 1);
}

TEST(BoatClass, RejectsUnknownNameWithTheAcceptedList) {
  try {
    ParseBoatClass("3x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("3x"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("8+"), std::string::npos);
  }
}

}  // namespace
}  // namespace crewsim::physics

#include <cmath>

#include "crewsim/physics/frames.h"

namespace crewsim::physics {
namespace {

// The right-hand side's SinCos agrees with libm over its polynomial range and
// falls back to libm beyond it.
TEST(Frames, SinCosMatchesLibm) {
  double worst = 0.0;
  for (double x = -2.0; x <= 2.0; x += 1e-4) {
    double s = 0.0, c = 0.0;
    SinCos(x, &s, &c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 1e-15);
}

}  // namespace
}  // namespace crewsim::physics
