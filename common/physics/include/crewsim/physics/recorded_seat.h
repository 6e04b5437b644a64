// A seat driven by time-stamped rig samples: the paper's force path.
//
// The rig measures the oar angles (alpha, phi) of each oar, the handle force F
// (from the PDD, eq. 7), the seat position and, optionally, the shoulders.
// The blade force is the massless-lever image of F (26): F_bn = F l_i / l_b;
// the water does not push back (no blade slip, as in the paper).
//
// Between samples, every signal is a Catmull-Rom cubic in time (C1), whose
// derivative gives the rates; the seat and trunk accelerations are the
// derivative of those (piecewise linear), so the right-hand side stays
// continuous. Offline this is a centred interpolation; a live integrator uses
// the same class on its jitter buffer with a delay of one sample.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "crewsim/physics/seat_source.h"

namespace crewsim::physics {

/// One rig sample, hull frame quantities, SI.
struct RigSample {
  double t = 0.0;       ///< s, strictly increasing
  double x_SF = 0.6;    ///< seat position from the stretcher point F, m
  /// Trunk angle from the hull +x axis, rad; NaN when the shoulders are not
  /// measured (then the paper's rule: shoulders above the seat, theta = pi/2).
  double theta = std::numeric_limits<double>::quiet_NaN();
  std::array<double, kMaxOarsPerSeat> phi{0.0, 0.0};    ///< rad
  std::array<double, kMaxOarsPerSeat> alpha{0.0, 0.0};  ///< rad
  std::array<double, kMaxOarsPerSeat> F{0.0, 0.0};      ///< handle force, N
};

class RecordedSeat final : public SeatSource {
 public:
  /// Validates the samples (finite, time increasing, ranges); throws
  /// crewsim::Error naming the sample index and field.
  RecordedSeat(std::vector<RigSample> samples, int n_oars, double l_i, double l_b);
  void Evaluate(double t, const double* y, double v, SeatKinematics* out) const override;
  double t_begin() const { return samples_.front().t; }
  double t_end() const { return samples_.back().t; }

 private:
  std::vector<RigSample> samples_;
  int n_oars_;
  double l_i_, l_b_;
  mutable std::size_t cursor_ = 0;  // last interval used: O(1) lookups in time order
};

}  // namespace crewsim::physics
