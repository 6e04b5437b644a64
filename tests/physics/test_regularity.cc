#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "crewsim/physics/regularity.h"
#include "crewsim/util/check.h"

namespace crewsim::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Strokes with catches at t_first + k T (k = 0 .. n_strokes).
std::vector<Stroke> PeriodicStrokes(double t_first, double T, int n_strokes) {
  std::vector<Stroke> strokes;
  for (int k = 0; k < n_strokes; ++k) {
    Stroke s;
    s.t_catch = t_first + k * T;
    s.t_finish = s.t_catch + 0.4 * T;
    s.t_next_catch = s.t_catch + T;
    strokes.push_back(s);
  }
  return strokes;
}

// f(u) > 0 on the cycle: a hull-speed-like profile.
double Profile(double u) { return 2.0 + std::sin(2 * kPi * u) + 0.3 * std::cos(4 * kPi * u); }

// y(t) = gain_k f(u) in stroke k (u = normalised cycle time).
std::vector<double> Synth(double rate, double t_first, double T, int n_strokes,
                          const std::vector<double>& gain) {
  std::vector<double> y(static_cast<std::size_t>((t_first + (n_strokes + 1) * T) * rate));
  for (std::size_t j = 0; j < y.size(); ++j) {
    const double c = (static_cast<double>(j) / rate - t_first) / T;
    const double k = std::floor(c);
    const auto ki = static_cast<std::size_t>(std::clamp(k, 0.0, double(gain.size() - 1)));
    y[j] = gain[ki] * Profile(c - k);
  }
  return y;
}

TEST(Regularity, ZeroForAnExactlyPeriodicSignal) {
  for (double rate : {25.0, 50.0, 100.0, 1000.0}) {
    for (double t_first : {0.113, 0.5}) {
      const double T = 2.0371;  // non-integer samples per stroke at every rate
      const std::vector<double> gain(12, 1.0);
      const auto y = Synth(rate, t_first, T, 12, gain);
      const auto r = ComputeRegularity(SignalView(y, rate), PeriodicStrokes(t_first, T, 12));
      EXPECT_EQ(r.n_strokes, 12u);
      EXPECT_EQ(r.n_excluded, 0u);
      std::printf("periodic, %6.0f Hz, first catch %.3f s: lambda = %.3g\n", rate, t_first,
                  r.lambda);
      // The residual is the 4-point interpolation error, O(h^4): measured
      // 3.6e-6 at 25 Hz, 2.3e-7 at 50 Hz, 1.4e-8 at 100 Hz, 1.4e-12 at 1 kHz.
      const double tol = rate < 30 ? 4e-5 : rate < 60 ? 3e-6 : rate < 200 ? 2e-7 : 2e-11;
      EXPECT_LT(r.lambda, tol) << "rate " << rate;
      EXPECT_NEAR(r.mean[25], Profile(r.u[25]), 1e-4);
    }
  }
}

TEST(Regularity, AlternatingAmplitudeMatchesTheClosedForm) {
  // Gains a(1 + e), a(1 - e) alternately over N = 2M strokes: every bin has
  // mean a f and sample sigma a f e sqrt(N / (N - 1)), so lambda = e sqrt(N / (N - 1)).
  const double e = 0.08, a = 3.0, rate = 100, T = 1.87;
  const int N = 10;
  std::vector<double> gain;
  for (int k = 0; k < N; ++k) gain.push_back(a * (k % 2 == 0 ? 1 + e : 1 - e));
  const auto y = Synth(rate, 0.21, T, N, gain);
  const auto r = ComputeRegularity(SignalView(y, rate), PeriodicStrokes(0.21, T, N));
  const double expected = e * std::sqrt(double(N) / (N - 1));
  // The gain jumps at each catch, so the interpolation stencil of the first
  // and last bins straddles a step; every other bin is exact to ~1e-6.
  for (std::size_t i = 2; i + 2 < r.z.size(); ++i) EXPECT_NEAR(r.z[i], expected, 1e-5) << i;
  EXPECT_NEAR(r.lambda, expected, 2e-4);
  EXPECT_NEAR(r.std[40] / r.mean[40], expected, 1e-4);
}

TEST(Regularity, GrowsMonotonicallyWithStrokeToStrokeVariability) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> r_k(15);
  for (double& v : r_k) v = n01(rng);
  double previous = -1.0;
  for (double spread : {0.0, 0.01, 0.02, 0.05, 0.1, 0.2}) {
    std::vector<double> gain;
    for (double v : r_k) gain.push_back(1.0 + spread * v);
    const auto y = Synth(100, 0.3, 2.2, 15, gain);
    const double lambda =
        ComputeRegularity(SignalView(y, 100), PeriodicStrokes(0.3, 2.2, 15)).lambda;
    std::printf("spread %.2f: lambda = %.4g\n", spread, lambda);
    EXPECT_GT(lambda, previous) << "spread " << spread;
    previous = lambda;
  }
}

TEST(Regularity, ExcludesBinsWhereTheMeanVanishes) {
  // A force that is zero during the recovery (u >= 0.4).
  const double rate = 200, T = 2.0;
  std::vector<double> y(static_cast<std::size_t>(9 * T * rate));
  for (std::size_t j = 0; j < y.size(); ++j) {
    double u = static_cast<double>(j) / rate / T;
    u -= std::floor(u);
    y[j] = u < 0.4 ? 600.0 * std::sin(kPi * u / 0.4) : 0.0;
  }
  const auto r = ComputeRegularity(SignalView(y, rate), PeriodicStrokes(0.0, T, 8));
  EXPECT_GE(r.n_excluded, 60u);  // the recovery bins, and the drive ends below 5 %
  EXPECT_EQ(r.n_included + r.n_excluded, 100u);
  EXPECT_FALSE(r.included[80]);
  EXPECT_TRUE(std::isnan(r.z[80]));
  EXPECT_TRUE(r.included[20]);
  EXPECT_LT(r.lambda, 1e-3);
}

TEST(Regularity, RawSampleBinningFollowsThePaperAndSeesWithinBinSpread) {
  const double rate = 100, T = 2.0371;
  const auto y = Synth(rate, 0.11, T, 15, std::vector<double>(15, 1.0));
  RegularityParams p;
  p.method = BinningMethod::kRawSamples;
  const auto r = ComputeRegularity(SignalView(y, rate), PeriodicStrokes(0.11, T, 15), p);
  std::printf("periodic, raw-sample binning: lambda = %.3g\n", r.lambda);
  std::size_t total = 0;
  for (auto c : r.count) total += c;
  EXPECT_NEAR(double(total), 15 * T * rate, 15.0);  // every sample of every stroke, once
  EXPECT_GT(r.lambda, 1e-4);  // a periodic signal still has within-bin spread
  EXPECT_LT(r.lambda, 2e-2);
}

TEST(Regularity, NearZeroWithStrokesFoundBySegmentation) {
  // Oar angle and a speed profile sharing one exact period; strokes detected
  // from the angle (timing error ~0.05 ms at 100 Hz) leave lambda tiny.
  const double rate = 100, T = 2.0371, t_first = 0.43;
  std::vector<double> phi(static_cast<std::size_t>(15 * T * rate));
  for (std::size_t k = 0; k < phi.size(); ++k) {
    phi[k] = -0.2 - 0.7 * std::cos(2 * kPi * (static_cast<double>(k) / rate - t_first) / T);
  }
  const auto strokes = SegmentStrokes(SignalView(phi, rate));
  ASSERT_GE(strokes.size(), 12u);
  const auto y = Synth(rate, t_first, T, 15, std::vector<double>(15, 1.0));
  const auto r = ComputeRegularity(SignalView(y, rate), strokes);
  std::printf("periodic, strokes from segmentation: lambda = %.3g\n", r.lambda);
  EXPECT_LT(r.lambda, 5e-4);  // measured 4.3e-5
}

TEST(Regularity, RejectsBadInput) {
  const std::vector<double> y(1000, 1.0);
  EXPECT_THROW(ComputeRegularity(SignalView(y, 100), PeriodicStrokes(0.0, 2.0, 1)), Error);
  EXPECT_THROW(ComputeRegularity(SignalView(y, 100), PeriodicStrokes(7.0, 2.0, 4)), Error);  // 1 inside
  RegularityParams p;
  EXPECT_NO_THROW(p.validate());
  p.n_bins = 0;
  EXPECT_THROW(p.validate(), Error);
  p = {};
  p.min_abs_mean_fraction = -0.1;
  EXPECT_THROW(p.validate(), Error);
  p.min_abs_mean_fraction = 1.1;
  EXPECT_THROW(p.validate(), Error);
}

TEST(InterpolateCubic, ExactForCubics) {
  std::vector<double> y(20);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = 0.5 + static_cast<double>(k) * 0.1;
    y[k] = 1 - 2 * t + 0.5 * t * t * t;
  }
  const SignalView v(y, 10.0, 0.5);
  for (double t : {0.5, 0.53, 1.234, 2.38, 2.4}) {
    EXPECT_NEAR(InterpolateCubic(v, t), 1 - 2 * t + 0.5 * t * t * t, 1e-12) << t;
  }
}

}  // namespace
}  // namespace crewsim::physics
