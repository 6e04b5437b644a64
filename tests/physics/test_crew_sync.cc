#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "crewsim/physics/crew_sync.h"
#include "crewsim/util/check.h"

namespace crewsim::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Oar angle of a seat whose stroke runs `delay` s behind the stroke seat's.
std::vector<double> SeatPhi(double rate, double delay, double noise, unsigned seed) {
  const double T = 60.0 / 34, d = 0.44, t_first = 0.4;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> y(static_cast<std::size_t>(60.0 * rate));
  for (std::size_t k = 0; k < y.size(); ++k) {
    double u = (static_cast<double>(k) / rate - delay - t_first) / T;
    u -= std::floor(u);
    const double th = u < d ? u / (2 * d) : 0.5 + (u - d) / (2 * (1 - d));
    y[k] = -0.15 - 0.7 * std::cos(2 * kPi * th) + noise * n01(rng);
  }
  return y;
}

struct SyncCase {
  double rate;
  double noise;
  double tol_ms;
};

class CrewSyncSweep : public ::testing::TestWithParam<SyncCase> {};

TEST_P(CrewSyncSweep, RecoversKnownSeatDelays) {
  const SyncCase c = GetParam();
  const std::vector<double> delays{0.0, 0.015, -0.008, 0.030};  // s; seat 0 is the stroke seat
  std::vector<std::vector<Stroke>> seats;
  for (std::size_t i = 0; i < delays.size(); ++i) {
    const auto phi = SeatPhi(c.rate, delays[i], c.noise, static_cast<unsigned>(11 + i));
    seats.push_back(SegmentStrokes(SignalView(phi, c.rate)));
  }
  const auto sync = ComputeCrewSync(seats);
  ASSERT_EQ(sync.size(), delays.size());
  EXPECT_EQ(sync[0].catches.mean_ms, 0.0);
  for (std::size_t i = 1; i < delays.size(); ++i) {
    const SeatSync& s = sync[i];
    std::printf("%5.0f Hz noise %.3f seat %zu: catch %+.2f ms (std %.2f), finish %+.2f ms (std %.2f)\n",
                c.rate, c.noise, i, s.catches.mean_ms, s.catches.std_ms, s.finishes.mean_ms,
                s.finishes.std_ms);
    EXPECT_NEAR(s.catches.mean_ms, delays[i] * 1e3, c.tol_ms) << "seat " << i;
    EXPECT_NEAR(s.finishes.mean_ms, delays[i] * 1e3, c.tol_ms) << "seat " << i;
    EXPECT_GE(s.catches.n_matched, 30u);
    EXPECT_LE(s.catches.n_unmatched + s.catches.n_reference_missed, 2u);
  }
}

INSTANTIATE_TEST_SUITE_P(RatesAndNoise, CrewSyncSweep,
                         ::testing::Values(SyncCase{50, 0.0, 0.5}, SyncCase{100, 0.0, 0.2},
                                           SyncCase{1000, 0.0, 0.05}, SyncCase{50, 0.002, 2.0},
                                           SyncCase{100, 0.002, 1.5},
                                           SyncCase{1000, 0.002, 1.0}));

TEST(MatchEvents, PairsNearestOneToOneAndCountsTheRest) {
  const std::vector<double> ref{1.0, 3.0, 5.0, 7.0};
  // 3.02 and 3.10 both nearest 3.0: keep 3.02; 9.0 is out of range; 7.0 is missed.
  const std::vector<double> seat{1.01, 3.02, 3.10, 4.98, 9.0};
  const EventSync s = MatchEvents(seat, ref, 0.3);
  EXPECT_EQ(s.n_matched, 3u);
  EXPECT_EQ(s.n_unmatched, 2u);
  EXPECT_EQ(s.n_reference_missed, 1u);
  EXPECT_NEAR(s.mean_ms, (10.0 + 20.0 - 20.0) / 3.0, 1e-9);
  const double m = 10.0 / 3.0;
  const double var = ((10 - m) * (10 - m) + (20 - m) * (20 - m) + (-20 - m) * (-20 - m)) / 2.0;
  EXPECT_NEAR(s.std_ms, std::sqrt(var), 1e-9);
  const EventSync none = MatchEvents(seat, {}, 0.3);
  EXPECT_EQ(none.n_matched, 0u);
  EXPECT_TRUE(std::isnan(none.mean_ms));
}

TEST(CrewSyncParams, EveryBoundThrows) {
  CrewSyncParams p;
  EXPECT_NO_THROW(p.validate(2));
  p.stroke_seat = 2;
  EXPECT_THROW(p.validate(2), Error);
  p = {};
  p.max_offset = 0.0;
  EXPECT_THROW(p.validate(2), Error);
  p.max_offset = 3.0;
  EXPECT_THROW(p.validate(2), Error);
  EXPECT_THROW(ComputeCrewSync({}), Error);  // no seats
}

}  // namespace
}  // namespace crewsim::physics
