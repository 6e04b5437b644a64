#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "crewsim/physics/pdd.h"
#include "crewsim/util/check.h"
#include "crewsim_test_util.h"

namespace crewsim::physics {
namespace {

using test::RelNear;

TEST(Pdd, DefaultsValidate) { EXPECT_NO_THROW(PddParams{}.validate()); }

TEST(Pdd, TorqueClosedForms) {
  PddParams p;
  p.c_v = 2e-3;
  p.c_c = 0.05;
  const double w = 120.0, wd = 30.0;
  // (2) C_f = c_q w^2 + c_v w + c_c; (1) C_t = C_f + I wd
  EXPECT_DOUBLE_EQ(ResistingTorque(p, w), p.c_q * w * w + p.c_v * w + p.c_c);
  EXPECT_DOUBLE_EQ(DrivingTorque(p, w, wd), ResistingTorque(p, w) + p.I_pdd * wd);
  // At the default (DF 120, steady 130 rad/s) the hand force is 148 N, the
  // order of a sculling drive: (7) 64 x 2.028 / 0.88.
  const double F = HandForceFromTorque(PddParams{}, DrivingTorque(PddParams{}, 130.0, 0.0));
  EXPECT_NEAR(F, 64.0 * 120e-6 * 130.0 * 130.0 / 0.88, 1e-9);
  EXPECT_GT(F, 100.0);
  EXPECT_LT(F, 300.0);
}

TEST(Pdd, HandForceRoundTrip) {
  PddParams p;
  p.eta_t = 0.87;
  for (double F : {-20.0, 0.0, 150.0, 600.0}) {
    EXPECT_NEAR(HandForceFromTorque(p, TorqueFromHandForce(p, F)), F, 1e-12 * (1 + std::abs(F)));
  }
  // (7) F = tau1 tau2 eta_t C_t / r
  EXPECT_DOUBLE_EQ(HandForceFromTorque(p, 2.0), 4.0 * 16.0 * 0.87 * 2.0 / 0.88);
  // the acceleration from F satisfies (1)-(2)
  const double w = 110.0, F = 300.0;
  const double wd = FlywheelAcceleration(p, w, F);
  EXPECT_NEAR(HandForceFromTorque(p, DrivingTorque(p, w, wd)), F, 1e-10);
}

TEST(Pdd, NamedSetsSpanTheConcept2Range) {
  const PddParams d1 = MakePdd(PddFlywheel::kConcept2, 1);
  const PddParams d10 = MakePdd(PddFlywheel::kConcept2, 10);
  EXPECT_NEAR(d1.c_q, 80e-6, 1e-15);
  EXPECT_NEAR(d10.c_q, 220e-6, 1e-15);
  EXPECT_DOUBLE_EQ(d1.I_pdd, 0.101545);
  for (auto fw : {PddFlywheel::kLight, PddFlywheel::kConcept2, PddFlywheel::kHeavy}) {
    double last = 0.0;
    for (int d = 1; d <= 10; ++d) {
      const PddParams p = MakePdd(fw, d);
      EXPECT_NO_THROW(p.validate()) << PddFlywheelName(fw) << " damper " << d;
      EXPECT_GT(p.c_q, last);
      last = p.c_q;
    }
  }
  EXPECT_LT(MakePdd(PddFlywheel::kLight, 5).c_q, MakePdd(PddFlywheel::kHeavy, 5).c_q);
  EXPECT_LT(MakePdd(PddFlywheel::kLight, 5).I_pdd, MakePdd(PddFlywheel::kHeavy, 5).I_pdd);
  EXPECT_THROW(MakePdd(PddFlywheel::kConcept2, 0), Error);
  EXPECT_THROW(MakePdd(PddFlywheel::kConcept2, 11), Error);
  EXPECT_EQ(PddFlywheelName(PddFlywheel::kHeavy), "heavy");
}

// Synthetic calibration: F_measured = eta_true (7) + deterministic "noise".
std::vector<PddCalibrationSample> Calibration(const PddParams& p, double eta_true, double noise) {
  std::vector<PddCalibrationSample> out;
  for (int k = 0; k < 200; ++k) {
    PddCalibrationSample s;
    s.theta_dot = 50.0 + 0.75 * k;  // 50 .. 199 rad/s
    s.theta_ddot = 40.0 * std::sin(0.3 * k);
    const double x = p.tau1 * p.tau2 * DrivingTorque(p, s.theta_dot, s.theta_ddot) / p.r;
    s.F_measured = eta_true * x + noise * std::sin(1.7 * k + 0.4);
    // outside the band the device behaves differently: must be ignored
    if (s.theta_dot < 90.0 || s.theta_dot > 160.0) s.F_measured *= 1.5;
    out.push_back(s);
  }
  return out;
}

TEST(Pdd, EtaFitRecoversTheTruthInTheBand) {
  const PddParams p;
  const EtaFit exact = FitTransmissionEfficiency(p, Calibration(p, 0.82, 0.0));
  EXPECT_NEAR(exact.eta_t, 0.82, 1e-12);
  EXPECT_LT(exact.residual_rms, 1e-9);
  // 0.75 rad/s spacing from 50: samples 54..146 lie in [90, 160]
  EXPECT_EQ(exact.n_used, 93);
  const EtaFit noisy = FitTransmissionEfficiency(p, Calibration(p, 0.82, 5.0));
  EXPECT_NEAR(noisy.eta_t, 0.82, 5e-3);
  // the residual is the injected 5 N sinusoid: RMS 5 / sqrt(2)
  EXPECT_NEAR(noisy.residual_rms, 5.0 / std::sqrt(2.0), 0.3);
}

TEST(Pdd, EtaFitThrowsWithTooFewSamples) {
  const PddParams p;
  std::vector<PddCalibrationSample> few = {{100.0, 0.0, 100.0}, {120.0, 0.0, 140.0},
                                           {200.0, 0.0, 300.0}};
  EXPECT_THROW(FitTransmissionEfficiency(p, few), Error);  // 2 in band < 3
  EXPECT_NO_THROW(FitTransmissionEfficiency(p, few, 90.0, 160.0, 2));
  EXPECT_THROW(FitTransmissionEfficiency(p, few, 90.0, 160.0, 1), Error);
  EXPECT_THROW(FitTransmissionEfficiency(p, few, 160.0, 90.0), Error);
  few[0].F_measured = std::nan("");
  EXPECT_THROW(FitTransmissionEfficiency(p, few, 90.0, 160.0, 2), Error);
}

TEST(Pdd, DragFromFreeDecay) {
  // exact free decay: theta_dot(t) = w0 / (1 + w0 c_q t / I)
  PddParams p = MakePdd(PddFlywheel::kConcept2, 5);
  const double w0 = 150.0;
  std::vector<double> t, w;
  for (int k = 0; k < 100; ++k) {  // 1 s of recovery at 100 Hz
    t.push_back(0.01 * k);
    w.push_back(w0 / (1.0 + w0 * p.c_q * t.back() / p.I_pdd));
  }
  const DecayFit fit = EstimateDragFromDecay(p, t, w);
  EXPECT_TRUE(RelNear(fit.c_q, p.c_q, 1e-9));
  EXPECT_TRUE(RelNear(fit.drag_factor, p.c_q * 1e6, 1e-9));
  EXPECT_EQ(fit.n_used, 100);
  EXPECT_LT(fit.residual_rms, 1e-12);
  // quantised encoder speed (0.5 rad/s steps) still gives DF within 2 %
  for (double& x : w) x = 0.5 * std::round(x / 0.5);
  EXPECT_TRUE(RelNear(EstimateDragFromDecay(p, t, w).c_q, p.c_q, 0.02));
}

TEST(Pdd, DragFromDecayRejectsBadInput) {
  const PddParams p;
  EXPECT_THROW(EstimateDragFromDecay(p, {0.0, 0.1}, {100.0, 99.0}), Error);
  EXPECT_THROW(EstimateDragFromDecay(p, {0.0, 0.1, 0.2}, {100.0, 99.0}), Error);
  EXPECT_THROW(EstimateDragFromDecay(p, {0.0, 0.1, 0.2}, {100.0, 20.0, 19.0}), Error);
  EXPECT_THROW(EstimateDragFromDecay(p, {0.0, 0.1, 0.2}, {100.0, NAN, 98.0}), Error);
  EXPECT_THROW(EstimateDragFromDecay(p, {0.1, 0.1, 0.1}, {100.0, 99.0, 98.0}), Error);
}

TEST(Pdd, EveryBoundThrows) {
  const std::vector<std::function<void(PddParams&)>> bad = {
      [](PddParams& p) { p.c_q = 0.0; },       [](PddParams& p) { p.c_q = 1.0; },
      [](PddParams& p) { p.c_q = NAN; },       [](PddParams& p) { p.c_v = -1e-3; },
      [](PddParams& p) { p.c_c = -0.1; },      [](PddParams& p) { p.I_pdd = 0.0; },
      [](PddParams& p) { p.I_pdd = 11.0; },    [](PddParams& p) { p.tau1 = 0.0; },
      [](PddParams& p) { p.tau2 = -16.0; },    [](PddParams& p) { p.eta_t = 0.0; },
      [](PddParams& p) { p.eta_t = 3.5; },     [](PddParams& p) { p.r = 0.1; },
      [](PddParams& p) { p.r = 2.5; },         [](PddParams& p) { p.omega_min_valid = -1.0; },
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    PddParams p;
    bad[i](p);
    EXPECT_THROW(p.validate(), Error) << "case " << i;
  }
  try {
    PddParams p;
    p.eta_t = 4.0;
    p.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("PddParams.eta_t = 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace crewsim::physics
