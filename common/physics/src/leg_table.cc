#include "crewsim/physics/leg_table.h"

#include <algorithm>
#include <cmath>

#include "crewsim/physics/rower_model.h"
#include "crewsim/util/check.h"

namespace crewsim::physics {

LegTable::LegTable(const RowerSegments& seg, const Vector2& p_HF_H, double h_SF, double x_min,
                   double x_max, int n)
    : x0_(x_min), n_(n) {
  CREWSIM_THROW_UNLESS(n >= 4 && x_max > x_min, "LegTable needs n >= 4 and x_max > x_min, got n = ",
                       n, ", x in [", x_min, ", ", x_max, "]");
  dx_ = (x_max - x_min) / (n - 1);
  inv_dx_ = 1.0 / dx_;
  rows_.resize(static_cast<std::size_t>(n));
  constexpr int kLeg[] = {kPelvis, kThigh, kCalf};
  for (int i = 0; i < n; ++i) {
    const double x = x_min + dx_ * i;
    // With x_dot = 1 and x_ddot = 0: v_rel = p', a_rel = p'', gamma_dot = gamma', ...
    RowerPoints pts;
    pts.p_HS_H = p_HF_H + Vector2(x, h_SF);
    pts.v_HS_H = Vector2(1.0, 0.0);
    pts.p_HSh_H = pts.p_HS_H + Vector2(0.0, seg.l_trunk);
    pts.v_HSh_H = pts.v_HS_H;
    pts.p_HHa_H = pts.p_HSh_H + Vector2(-0.3, -0.2);
    pts.v_HHa_H = pts.v_HS_H;
    RowerBodies bodies;
    ComputeRowerBodies(seg, p_HF_H, pts, &bodies);
    auto& row = rows_[static_cast<std::size_t>(i)];
    row.fill(0.0);
    double m = 0.0;
    for (int b : kLeg) {
      const BodyKinematics& k = bodies.body[static_cast<std::size_t>(b)];
      const Vector2& p = k.p_HG_H;
      const Vector2& dp = k.v_HG_H;
      const Vector2& ddp = k.a_HG_H;
      m += k.m;
      row[0] += k.m * p.x();
      row[1] += k.m * p.y();
      row[2] += k.m * dp.x();
      row[3] += k.m * dp.y();
      row[4] += k.m * ddp.x();
      row[5] += k.m * ddp.y();
      row[6] += k.m * p.squaredNorm() + k.I;
      row[7] += k.m * Cross2(p, dp) + k.I * k.gamma_r_dot;
      row[8] += k.m * Cross2(p, ddp) + k.I * k.gamma_r_ddot;
      row[9] += k.m * p.dot(dp);
    }
    m_ = m;
  }
}

LegAggregates LegTable::At(double x) const {
  // Catmull-Rom on the uniform grid; clamped at the ends.
  const double u = std::clamp((x - x0_) * inv_dx_, 0.0, static_cast<double>(n_ - 1) - 1e-9);
  const int i = static_cast<int>(u);
  const double t = u - i, t2 = t * t, t3 = t2 * t;
  const double w0 = -0.5 * t3 + t2 - 0.5 * t;
  const double w1 = 1.5 * t3 - 2.5 * t2 + 1.0;
  const double w2 = -1.5 * t3 + 2.0 * t2 + 0.5 * t;
  const double w3 = 0.5 * t3 - 0.5 * t2;
  const auto& r0 = rows_[static_cast<std::size_t>(std::max(i - 1, 0))];
  const auto& r1 = rows_[static_cast<std::size_t>(i)];
  const auto& r2 = rows_[static_cast<std::size_t>(std::min(i + 1, n_ - 1))];
  const auto& r3 = rows_[static_cast<std::size_t>(std::min(i + 2, n_ - 1))];
  double v[kFields];
  for (int f = 0; f < kFields; ++f) {
    const auto k = static_cast<std::size_t>(f);
    v[f] = w0 * r0[k] + w1 * r1[k] + w2 * r2[k] + w3 * r3[k];
  }
  LegAggregates a;
  a.m = m_;
  a.S0 = {v[0], v[1]};
  a.S1 = {v[2], v[3]};
  a.S2 = {v[4], v[5]};
  a.J0 = v[6];
  a.K1 = v[7];
  a.K2 = v[8];
  a.D1 = v[9];
  return a;
}

}  // namespace crewsim::physics
