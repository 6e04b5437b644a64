#include "crewsim/physics/handle_force_estimator.h"

#include <cmath>

#include "crewsim/util/check.h"

namespace crewsim::physics {

void HandForceEstimatorConfig::validate() const {
  CREWSIM_THROW_UNLESS(window_samples >= 3 && window_samples <= HandForceEstimator::kMaxWindow,
                       "HandForceEstimatorConfig.window_samples = ", window_samples,
                       ": must be in [3, ", HandForceEstimator::kMaxWindow, "]");
  util::RequireInRange("HandForceEstimatorConfig", "max_gap_s", max_gap_s, 1e-4, 10.0, "s");
}

HandForceEstimator::HandForceEstimator(const PddParams& pdd,
                                       const HandForceEstimatorConfig& config)
    : pdd_(pdd), config_(config) {
  pdd_.validate();
  config_.validate();
}

void HandForceEstimator::Reset() {
  head_ = 0;
  fill_ = 0;
  last_ = HandForceEstimate{};
}

HandForceEstimate HandForceEstimator::Update(double t, double theta_dot) {
  // reject bad input: counted, the window is left as it was
  if (!std::isfinite(t) || !std::isfinite(theta_dot) || (has_last_time_ && !(t > last_time_))) {
    ++rejected_;
    last_.valid = false;
    return last_;
  }
  if (has_last_time_ && t - last_time_ > config_.max_gap_s) {
    ++gap_resets_;
    Reset();
  }
  has_last_time_ = true;
  last_time_ = t;

  const int n_win = config_.window_samples;
  t_[static_cast<std::size_t>(head_)] = t;
  w_[static_cast<std::size_t>(head_)] = theta_dot;
  head_ = (head_ + 1) % n_win;
  if (fill_ < n_win) ++fill_;

  HandForceEstimate est;
  if (fill_ < n_win) {
    est.valid = false;
    last_ = est;
    return last_;
  }

  // least-squares line w = w_c + theta_ddot (t - t_c) through the window;
  // times are taken relative to the newest sample to keep precision
  double st = 0.0, sw = 0.0;
  for (int k = 0; k < n_win; ++k) {
    st += t_[static_cast<std::size_t>(k)] - t;
    sw += w_[static_cast<std::size_t>(k)];
  }
  const double n = static_cast<double>(n_win);
  const double tc_rel = st / n, w_c = sw / n;
  double stt = 0.0, stw = 0.0;
  for (int k = 0; k < n_win; ++k) {
    const double dt = t_[static_cast<std::size_t>(k)] - t - tc_rel;
    stt += dt * dt;
    stw += dt * (w_[static_cast<std::size_t>(k)] - w_c);
  }
  est.t_estimate = t + tc_rel;
  est.delay = -tc_rel;
  est.theta_dot = w_c;
  est.theta_ddot = stt > 0.0 ? stw / stt : 0.0;
  // (1)-(2) C_t = c_q theta_dot^2 + c_v theta_dot + c_c + I_pdd theta_ddot
  est.C_t = DrivingTorque(pdd_, est.theta_dot, est.theta_ddot);
  // (7) F = tau1 tau2 eta_t C_t / r
  est.F = HandForceFromTorque(pdd_, est.C_t);
  est.valid = stt > 0.0 && est.theta_dot >= pdd_.omega_min_valid;
  last_ = est;
  return last_;
}

}  // namespace crewsim::physics
