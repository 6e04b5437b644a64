#include "crewsim/physics/pdd.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crewsim/util/check.h"

namespace crewsim::physics {

void PddParams::validate() const {
  constexpr const char* kObj = "PddParams";
  util::RequireInRange(kObj, "c_q", c_q, 1e-6, 1e-2, "N m s^2");
  util::RequireNonNegative(kObj, "c_v", c_v, "N m s");
  util::RequireNonNegative(kObj, "c_c", c_c, "N m");
  util::RequireInRange(kObj, "I_pdd", I_pdd, 1e-3, 10.0, "kg m^2");
  util::RequirePositive(kObj, "tau1", tau1);
  util::RequirePositive(kObj, "tau2", tau2);
  util::RequireInRange(kObj, "eta_t", eta_t, 0.05, 3.0);
  util::RequireInRange(kObj, "r", r, 0.2, 2.0, "m");
  util::RequireNonNegative(kObj, "omega_min_valid", omega_min_valid, "rad/s");
}

double ResistingTorque(const PddParams& p, double theta_dot) {
  // (2) C_f = c_q theta_dot^2 + c_v theta_dot + c_c
  return p.c_q * theta_dot * theta_dot + p.c_v * theta_dot + p.c_c;
}

double DrivingTorque(const PddParams& p, double theta_dot, double theta_ddot) {
  // (1) C_t = C_f + C_i, (2) C_i = I_pdd theta_ddot
  return ResistingTorque(p, theta_dot) + p.I_pdd * theta_ddot;
}

double HandForceFromTorque(const PddParams& p, double C_t) {
  // (7) F = tau1 tau2 eta_t C_t / r
  return p.tau1 * p.tau2 * p.eta_t * C_t / p.r;
}

double TorqueFromHandForce(const PddParams& p, double F) {
  return F * p.r / (p.tau1 * p.tau2 * p.eta_t);
}

double FlywheelAcceleration(const PddParams& p, double theta_dot, double F) {
  return (TorqueFromHandForce(p, F) - ResistingTorque(p, theta_dot)) / p.I_pdd;
}

PddParams MakePdd(PddFlywheel flywheel, int damper) {
  CREWSIM_THROW_UNLESS(damper >= 1 && damper <= 10, "MakePdd: damper = ", damper,
                       ": must be in [1, 10]");
  double drag_scale = 1.0, inertia_scale = 1.0;
  switch (flywheel) {
    case PddFlywheel::kLight: drag_scale = 0.6; inertia_scale = 0.7; break;
    case PddFlywheel::kConcept2: break;
    case PddFlywheel::kHeavy: drag_scale = 1.5; inertia_scale = 1.4; break;
  }
  const double drag_factor = 80.0 + (220.0 - 80.0) * (damper - 1) / 9.0;
  PddParams p;
  p.c_q = drag_factor * 1e-6 * drag_scale;
  p.I_pdd = 0.101545 * inertia_scale;
  return p;
}

std::string PddFlywheelName(PddFlywheel flywheel) {
  switch (flywheel) {
    case PddFlywheel::kLight: return "light";
    case PddFlywheel::kConcept2: return "concept2";
    case PddFlywheel::kHeavy: return "heavy";
  }
  return "unknown";
}

EtaFit FitTransmissionEfficiency(const PddParams& p,
                                 const std::vector<PddCalibrationSample>& samples,
                                 double band_lo, double band_hi, int min_samples) {
  CREWSIM_THROW_UNLESS(band_lo < band_hi, "FitTransmissionEfficiency: band [", band_lo, ", ",
                       band_hi, "] is empty");
  CREWSIM_THROW_UNLESS(min_samples >= 2, "FitTransmissionEfficiency: min_samples = ",
                       min_samples, ": must be >= 2");
  // x_k = tau1 tau2 C_t,k / r, so that (7) reads F_k = eta_t x_k.
  const double gain = p.tau1 * p.tau2 / p.r;
  double sxx = 0.0, sxf = 0.0;
  int n = 0;
  for (const auto& s : samples) {
    util::RequireFinite("PddCalibrationSample", "theta_dot", s.theta_dot);
    util::RequireFinite("PddCalibrationSample", "theta_ddot", s.theta_ddot);
    util::RequireFinite("PddCalibrationSample", "F_measured", s.F_measured);
    if (s.theta_dot < band_lo || s.theta_dot > band_hi) continue;
    const double x = gain * DrivingTorque(p, s.theta_dot, s.theta_ddot);
    sxx += x * x;
    sxf += x * s.F_measured;
    ++n;
  }
  CREWSIM_THROW_UNLESS(n >= min_samples, "FitTransmissionEfficiency: ", n,
                       " samples in the band [", band_lo, ", ", band_hi, "] rad/s, need ",
                       min_samples);
  CREWSIM_THROW_UNLESS(sxx > 0.0, "FitTransmissionEfficiency: all torques are zero");
  EtaFit fit;
  fit.eta_t = sxf / sxx;
  fit.n_used = n;
  double ss = 0.0;
  for (const auto& s : samples) {
    if (s.theta_dot < band_lo || s.theta_dot > band_hi) continue;
    const double e = s.F_measured - fit.eta_t * gain * DrivingTorque(p, s.theta_dot, s.theta_ddot);
    ss += e * e;
  }
  fit.residual_rms = std::sqrt(ss / n);
  return fit;
}

DecayFit EstimateDragFromDecay(const PddParams& p, const std::vector<double>& t,
                               const std::vector<double>& theta_dot) {
  CREWSIM_THROW_UNLESS(t.size() == theta_dot.size(), "EstimateDragFromDecay: ", t.size(),
                       " times but ", theta_dot.size(), " speeds");
  // Ordinary least squares of y = 1/theta_dot on t, about the means for accuracy.
  double st = 0.0, sy = 0.0;
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    util::RequireFinite("EstimateDragFromDecay", "t", t[k]);
    util::RequireFinite("EstimateDragFromDecay", "theta_dot", theta_dot[k]);
    if (theta_dot[k] < p.omega_min_valid || theta_dot[k] <= 0.0) continue;
    t_min = std::min(t_min, t[k]);
    t_max = std::max(t_max, t[k]);
    st += t[k];
    sy += 1.0 / theta_dot[k];
    ++n;
  }
  CREWSIM_THROW_UNLESS(n >= 3, "EstimateDragFromDecay: ", n,
                       " samples above omega_min_valid, need 3");
  CREWSIM_THROW_UNLESS(t_max > t_min, "EstimateDragFromDecay: all sample times equal ", t_min);
  const double t_mean = st / n, y_mean = sy / n;
  double stt = 0.0, sty = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (theta_dot[k] < p.omega_min_valid || theta_dot[k] <= 0.0) continue;
    const double dt = t[k] - t_mean;
    stt += dt * dt;
    sty += dt * (1.0 / theta_dot[k] - y_mean);
  }
  DecayFit fit;
  fit.slope = sty / stt;
  // I theta_ddot = -c_q theta_dot^2  =>  d(1/theta_dot)/dt = c_q / I
  fit.c_q = fit.slope * p.I_pdd;
  fit.drag_factor = fit.c_q * 1e6;
  fit.n_used = n;
  double ss = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (theta_dot[k] < p.omega_min_valid || theta_dot[k] <= 0.0) continue;
    const double e = 1.0 / theta_dot[k] - (y_mean + fit.slope * (t[k] - t_mean));
    ss += e * e;
  }
  fit.residual_rms = std::sqrt(ss / n);
  return fit;
}

}  // namespace crewsim::physics
