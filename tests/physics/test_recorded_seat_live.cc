// Live RecordedSeat: FinalUntil() is exactly as far as later samples cannot change
// the signal (the integrator's early release relies on it).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "crewsim/physics/recorded_seat.h"

namespace crewsim::physics {
namespace {

constexpr double kH = 0.01;  // 100 Hz rig

RigSample Sample(double t, double value) {
  RigSample s;
  s.t = t;
  s.x_SF = 0.5 + 0.1 * value;
  s.phi = {-0.5 + 0.3 * value, 0.5 - 0.3 * value};
  s.alpha = {0.05 * value, -0.05 * value};
  s.F = {200.0 + 100.0 * value, 210.0 + 90.0 * value};
  return s;
}

LiveSeatOptions Live() {
  LiveSeatOptions o;
  o.keep_s = 5.0;
  return o;
}

SeatKinematics At(const RecordedSeat& seat, double t) {
  SeatKinematics k;
  seat.Evaluate(t, nullptr, 0.0, &k);
  return k;
}

// Equal up to rounding: on a grid point the B-spline may be evaluated from either
// neighbouring segment (u = 0 or u = 1), which agree to ~1e-12 of the value's scale.
void ExpectSame(const SeatKinematics& a, const SeatKinematics& b, double t) {
  auto near = [t](double x, double y, const char* what) {
    EXPECT_NEAR(x, y, 1e-9 * (1.0 + std::abs(x))) << what << " at t = " << t;
  };
  near(a.x_SF, b.x_SF, "x_SF");
  near(a.x_SF_dot, b.x_SF_dot, "x_SF_dot");
  near(a.x_ddot0, b.x_ddot0, "x_ddot0");
  for (int j = 0; j < 2; ++j) {
    near(a.oar[j].phi, b.oar[j].phi, "phi");
    near(a.oar[j].phi_dot, b.oar[j].phi_dot, "phi_dot");
    near(a.oar[j].F, b.oar[j].F, "F");
  }
}

TEST(RecordedSeatLive, FinalUntilNeedsAFixedGrid) {
  RecordedSeat seat(2, 0.88, 2.0, Live());
  EXPECT_EQ(seat.FinalUntil(), -HUGE_VAL);
  for (int k = 0; k < 7; ++k) ASSERT_TRUE(seat.Push(Sample(k * kH, 0.0), nullptr));
  EXPECT_EQ(seat.FinalUntil(), -HUGE_VAL) << "7 samples: grid not fixed yet";
  ASSERT_TRUE(seat.Push(Sample(7 * kH, 0.0), nullptr));
  // Newest sample on grid point 7: final up to grid point 6.
  EXPECT_NEAR(seat.FinalUntil(), 6 * kH, 1e-12);
}

// Pushing any later samples leaves the signal unchanged up to FinalUntil(), and the
// bound is tight: half a period past it, a later sample does change the signal.
void CheckFinality(double jitter_s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0), jit(-jitter_s, jitter_s);
  std::vector<RigSample> stream;
  for (int k = 0; k < 60; ++k) stream.push_back(Sample(k * kH + (k == 0 ? 0.0 : jit(rng)), value(rng)));
  for (int n = 10; n < 50; ++n) {
    RecordedSeat now(2, 0.88, 2.0, Live()), later(2, 0.88, 2.0, Live());
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(now.Push(stream[k], nullptr));
      ASSERT_TRUE(later.Push(stream[k], nullptr));
    }
    const double t_final = now.FinalUntil();
    ASSERT_TRUE(std::isfinite(t_final));
    ASSERT_LT(t_final, stream[n - 1].t);
    ASSERT_GT(t_final, stream[n - 1].t - 2.0 * kH - 2.0 * jitter_s);
    // Evaluate `now` first (as the integrator does), then let more samples arrive.
    std::vector<SeatKinematics> before;
    std::vector<double> ts;
    for (double t = t_final - 3.0 * kH; t <= t_final + 1e-12; t += kH / 7.0) ts.push_back(t);
    ts.push_back(t_final);
    for (double t : ts) before.push_back(At(now, t));
    for (int k = n; k < n + 5; ++k) ASSERT_TRUE(later.Push(stream[k], nullptr));
    for (std::size_t i = 0; i < ts.size(); ++i) ExpectSame(before[i], At(later, ts[i]), ts[i]);
    const double past = t_final + 0.5 * kH;
    EXPECT_GT(std::abs(At(now, past).x_SF - At(later, past).x_SF), 1e-9) << "n = " << n << ": the bound is not tight";
  }
}

TEST(RecordedSeatLive, SignalIsFinalUpToFinalUntilOnAGrid) { CheckFinality(0.0, 1); }
TEST(RecordedSeatLive, SignalIsFinalUpToFinalUntilWithJitteredStamps) { CheckFinality(0.002, 2); }

}  // namespace
}  // namespace crewsim::physics
