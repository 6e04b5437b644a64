// physics <-> message conversions: signs (third law), units (deg -> rad), vectors.
#include <gtest/gtest.h>

#include "crewsim/msg_physics/convert.h"

namespace crewsim::msg_physics {
namespace {

TEST(MsgPhysics, VectorsRoundTrip) {
  const physics::Vector3 v(1.5, -2.0, 0.25);
  EXPECT_EQ(ToPhysics(ToMsg(v)), v);
  const physics::Vector2 u(-3.0, 4.0);
  EXPECT_EQ(ToPhysics(ToMsg(u)), u);
}

TEST(MsgPhysics, SeatLoadsThirdLawAndOarlocks) {
  physics::SeatLoads l;
  l.rower.P_H = {-400.0, 120.0};  // stretcher pushes the rower toward the stern
  l.rower.Q_H = {0.0, 500.0};
  l.rower.M_s = 1.0;
  l.rower.M_h = 2.0;
  l.rower.M_k = 3.0;
  l.T_on_hull_H[0] = physics::Vector3(300.0, 5.0, -7.0);
  l.T_on_hull_H[1] = physics::Vector3(301.0, 6.0, 7.0);
  l.F_total = 650.0;
  const msg::SeatLoads m = ToMsg(l, 4, 3, 12.5);
  EXPECT_EQ(m.boat_id, 4u);
  EXPECT_EQ(m.seat, 3);
  EXPECT_EQ(m.t, 12.5);
  EXPECT_EQ(m.P_H.x, 400.0);   // the rower pushes the stretcher toward the bow
  EXPECT_EQ(m.P_H.y, -120.0);
  EXPECT_EQ(m.Q_H.y, -500.0);  // the rower's weight on the seat points down
  EXPECT_EQ(m.T_H[1].x, 301.0);
  EXPECT_EQ(m.T_H[1].y, 6.0);
  EXPECT_EQ(m.M_shoulder, 1.0);
  EXPECT_EQ(m.M_hip, 2.0);
  EXPECT_EQ(m.M_knee, 3.0);
  EXPECT_EQ(m.F_handles_total, 650.0);
}

TEST(MsgPhysics, StrokeMetricsAnglesInRadians) {
  physics::StrokeMetrics s;
  s.catch_angle_deg = -60.0;
  s.finish_angle_deg = 30.0;
  s.rate_spm = 32.0;
  StrokeContext c;
  c.boat_id = 1;
  c.seat = 8;
  c.stroke_index = 17;
  c.lambda = 0.93;
  c.sync_catch_offset = -0.01;
  const msg::StrokeMetrics m = ToMsg(s, c);
  EXPECT_NEAR(m.catch_angle, -physics::kPi / 3.0, 1e-15);
  EXPECT_NEAR(m.finish_angle, physics::kPi / 6.0, 1e-15);
  EXPECT_EQ(m.rate_spm, 32.0);
  EXPECT_EQ(m.stroke_index, 17u);
  EXPECT_EQ(m.lambda, 0.93);
  EXPECT_EQ(m.sync_catch_offset, -0.01);
}

}  // namespace
}  // namespace crewsim::msg_physics
