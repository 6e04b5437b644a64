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
  knots_.assign(static_cast<std::size_t>(n), Knot{});
  constexpr int kLeg[] = {kPelvis, kThigh, kCalf};
  for (std::size_t i = 0; i < knots_.size(); ++i) {
    const double x = x_min + dx_ * static_cast<double>(i);
    // With x_dot = 1 and x_ddot = 0: v_rel = p', a_rel = p'', gamma_dot =
    // gamma', gamma_ddot = gamma''.
    RowerPoints pts;
    pts.p_HS_H = p_HF_H + Vector2(x, h_SF);
    pts.v_HS_H = Vector2(1.0, 0.0);
    pts.p_HSh_H = pts.p_HS_H + Vector2(0.0, seg.l_trunk);
    pts.v_HSh_H = pts.v_HS_H;
    pts.p_HHa_H = pts.p_HSh_H + Vector2(-0.3, -0.2);
    pts.v_HHa_H = pts.v_HS_H;
    RowerBodies bodies;
    ComputeRowerBodies(seg, p_HF_H, pts, &bodies);
    Knot& k = knots_[i];
    double m = 0.0;
    for (int b_index : kLeg) {
      const BodyKinematics& b = bodies.body[static_cast<std::size_t>(b_index)];
      const Vector2 &p = b.p_HG_H, &dp = b.v_HG_H, &ddp = b.a_HG_H;
      m += b.m;
      k.f[0] += b.m * p.x();
      k.f[1] += b.m * p.y();
      k.df[0] += b.m * dp.x();
      k.df[1] += b.m * dp.y();
      k.ddf[0] += b.m * ddp.x();
      k.ddf[1] += b.m * ddp.y();
      k.f[2] += b.m * p.squaredNorm() + b.I;          // J0
      k.df[2] += 2.0 * b.m * p.dot(dp);
      k.ddf[2] += 2.0 * b.m * (dp.squaredNorm() + p.dot(ddp));
      k.f[3] += b.m * Cross2(p, dp) + b.I * b.gamma_r_dot;    // K1
      k.df[3] += b.m * Cross2(p, ddp) + b.I * b.gamma_r_ddot;  // K1' = K2
    }
    m_ = m;
  }
}

LegAggregates LegTable::At(double x) const {
  const double u = std::clamp((x - x0_) * inv_dx_, 0.0, static_cast<double>(n_ - 1) - 1e-9);
  const auto i = static_cast<std::size_t>(u);
  const double t = u - static_cast<double>(i), h = dx_, ih = inv_dx_;
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  // Quintic Hermite basis (value, d/dt, d2/dt2) for y0, y0', y0'', y1'', y1', y1.
  const double H0 = 1 - 10 * t3 + 15 * t4 - 6 * t5, dH0 = -30 * t2 + 60 * t3 - 30 * t4,
               ddH0 = -60 * t + 180 * t2 - 120 * t3;
  const double H1 = t - 6 * t3 + 8 * t4 - 3 * t5, dH1 = 1 - 18 * t2 + 32 * t3 - 15 * t4,
               ddH1 = -36 * t + 96 * t2 - 60 * t3;
  const double H2 = 0.5 * (t2 - 3 * t3 + 3 * t4 - t5), dH2 = 0.5 * (2 * t - 9 * t2 + 12 * t3 - 5 * t4),
               ddH2 = 0.5 * (2 - 18 * t + 36 * t2 - 20 * t3);
  const double H3 = 0.5 * (t3 - 2 * t4 + t5), dH3 = 0.5 * (3 * t2 - 8 * t3 + 5 * t4),
               ddH3 = 0.5 * (6 * t - 24 * t2 + 20 * t3);
  const double H4 = -4 * t3 + 7 * t4 - 3 * t5, dH4 = -12 * t2 + 28 * t3 - 15 * t4,
               ddH4 = -24 * t + 84 * t2 - 60 * t3;
  const double H5 = 10 * t3 - 15 * t4 + 6 * t5, dH5 = 30 * t2 - 60 * t3 + 30 * t4,
               ddH5 = 60 * t - 180 * t2 + 120 * t3;
  const Knot& a = knots_[i];
  const Knot& b = knots_[i + 1];
  double f[3], df[3], ddf[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const double c0 = a.f[k], c1 = h * a.df[k], c2 = h * h * a.ddf[k];
    const double c3 = h * h * b.ddf[k], c4 = h * b.df[k], c5 = b.f[k];
    f[k] = H0 * c0 + H1 * c1 + H2 * c2 + H3 * c3 + H4 * c4 + H5 * c5;
    df[k] = (dH0 * c0 + dH1 * c1 + dH2 * c2 + dH3 * c3 + dH4 * c4 + dH5 * c5) * ih;
    ddf[k] = (ddH0 * c0 + ddH1 * c1 + ddH2 * c2 + ddH3 * c3 + ddH4 * c4 + ddH5 * c5) * ih * ih;
  }
  // Cubic Hermite for K1 (value and slope at both knots).
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  const double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1, d01 = -6 * t2 + 6 * t, d11 = 3 * t2 - 2 * t;
  LegAggregates out;
  out.m = m_;
  out.S0 = {f[0], f[1]};
  out.S1 = {df[0], df[1]};
  out.S2 = {ddf[0], ddf[1]};
  out.J0 = f[2];
  out.D1 = 0.5 * df[2];
  out.K1 = h00 * a.f[3] + h10 * h * a.df[3] + h01 * b.f[3] + h11 * h * b.df[3];
  out.K2 = (d00 * a.f[3] + d10 * h * a.df[3] + d01 * b.f[3] + d11 * h * b.df[3]) * ih;
  return out;
}

}  // namespace crewsim::physics
