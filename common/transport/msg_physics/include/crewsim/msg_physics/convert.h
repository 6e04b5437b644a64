// The one place where physics types (crewsim::physics) become message structs
// (crewsim::msg, generated from idl/) and back. Library crewsim::msg_physics; it links
// crewsim::physics and crewsim::msg, never a DDS header (physics stays DDS-free and msg
// stays physics-free).
//
// Sign and unit conventions crossing the boundary:
//  * SeatLoads.P_H / Q_H in the message are the forces the rower applies ON the
//    foot-stretcher / seat (SPRINT's P and Q); physics::RowerLoads holds the forces ON the
//    rower, so the conversion negates them (Newton's third law).
//  * SeatLoads.T_H in the message is the oar's force on its oarlock, the planar (x, y)
//    part of physics::SeatLoads::T_on_hull_H.
//  * StrokeMetrics angles: physics uses degrees (catch_angle_deg), the message radians.
#pragma once

#include <cstdint>

#include "crewsim/msg/types.h"
#include "crewsim/physics/crew_loads.h"
#include "crewsim/physics/frames.h"
#include "crewsim/physics/stroke_metrics.h"

namespace crewsim::msg_physics {

msg::Vec2 ToMsg(const physics::Vector2& v);
msg::Vec3 ToMsg(const physics::Vector3& v);
physics::Vector2 ToPhysics(const msg::Vec2& v);
physics::Vector3 ToPhysics(const msg::Vec3& v);

/// Loads of one seat at simulation time t (s). Header left zero (the writer stamps it).
msg::SeatLoads ToMsg(const physics::SeatLoads& loads, uint32_t boat_id, uint8_t seat, double t);

/// Per-stroke metrics of one seat; lambda (regularity, eq. 32) and the synchronisation
/// offsets (s, this seat minus the stroke seat) come from the crew analysis (NaN = unknown).
struct StrokeContext {
  uint32_t boat_id = 0;
  uint8_t seat = 0;
  uint32_t stroke_index = 0;
  double lambda = 0.0;
  double sync_catch_offset = 0.0;
  double sync_finish_offset = 0.0;
};
msg::StrokeMetrics ToMsg(const physics::StrokeMetrics& m, const StrokeContext& ctx);

}  // namespace crewsim::msg_physics
