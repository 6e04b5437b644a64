// Session/race structs <-> crewsim::msg (see messages.h).
#include "crewsim/apps/messages.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crewsim/util/check.h"

namespace crewsim::apps {

std::uint32_t BoatNumber(const race::SessionFile& s, const std::string& boat_id) {
  if (const auto* c = s.FindCrew(boat_id)) return static_cast<std::uint32_t>(c->number);
  if (const auto* o = s.FindOpponent(boat_id)) return static_cast<std::uint32_t>(o->number);
  CREWSIM_THROW_UNLESS(false, "session '", s.name, "': no crew or opponent '", boat_id, "'");
  return 0;
}

std::string BoatIdOf(const race::SessionFile& s, std::uint32_t number) {
  for (const auto& c : s.crews) {
    if (static_cast<std::uint32_t>(c.number) == number) return c.id;
  }
  for (const auto& o : s.opponents) {
    if (static_cast<std::uint32_t>(o.number) == number) return o.id;
  }
  return {};
}

std::uint32_t RaceNumber(const race::SessionFile& s, const std::string& race_id) {
  for (std::size_t i = 0; i < s.races.size(); ++i) {
    if (s.races[i].id == race_id) return static_cast<std::uint32_t>(i + 1);
  }
  CREWSIM_THROW_UNLESS(false, "session '", s.name, "': no race '", race_id, "'");
  return 0;
}

msg::RowerSample ToMsg(const session::RowerSampleOut& s, std::uint32_t boat) {
  msg::RowerSample m;
  m.boat_id = boat;
  m.seat = static_cast<std::uint8_t>(s.seat);
  m.t = s.t;
  m.oar_count = static_cast<std::uint8_t>(s.n_oars);
  m.valid = msg::kRowerValidSeat;
  for (int j = 0; j < s.n_oars && j < 2; ++j) {
    const auto k = static_cast<std::size_t>(j);
    m.alpha[k] = s.sample.alpha[k];
    m.phi[k] = s.sample.phi[k];
    m.F_handle[k] = s.sample.F[k];
    m.valid |= j == 0 ? msg::kRowerValidOar0 : msg::kRowerValidOar1;
  }
  m.x_seat = s.sample.x_SF;
  if (std::isfinite(s.sample.theta)) {  // trunk angle measured (or synthesised)
    m.theta_trunk = s.sample.theta;
    m.valid |= msg::kRowerValidTrunk;
  }
  return m;
}

session::RowerSampleOut FromMsg(const msg::RowerSample& m, const std::string& crew) {
  session::RowerSampleOut s;
  s.crew = crew;
  s.seat = m.seat;
  s.station_id = m.header.writer_id;
  s.seq = m.header.seq;
  s.n_oars = m.oar_count;
  s.t = m.t;
  s.sample.t = m.t;
  s.sample.x_SF = m.x_seat;
  // Without a trunk angle the integrator uses the paper's rule (shoulders
  // above the seat).
  s.sample.theta = (m.valid & msg::kRowerValidTrunk) != 0 ? m.theta_trunk
                                                          : std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < 2; ++k) {
    s.sample.alpha[k] = m.alpha[k];
    s.sample.phi[k] = m.phi[k];
    s.sample.F[k] = m.F_handle[k];
  }
  return s;
}

msg::BoatState ToMsg(const session::BoatStateOut& b, std::uint32_t boat) {
  msg::BoatState m;
  m.boat_id = boat;
  m.t = b.t;
  m.distance = b.distance;
  m.speed = b.speed;
  m.acceleration = b.accel;
  m.heave = b.heave;
  m.pitch = b.pitch;
  m.stroke_rate_spm = b.stroke_rate_spm;
  m.split_500 = b.split_500;
  m.seat_count = static_cast<std::uint8_t>(b.seat_count);
  for (std::size_t i = 0; i < 8; ++i) m.seat_present[i] = b.seat_present[i];
  return m;
}

msg::BoatState ToMsg(const race::OpponentState& o, std::uint32_t boat) {
  msg::BoatState m;
  m.boat_id = boat;
  m.t = o.t;
  m.distance = o.distance;
  m.speed = o.speed;
  m.split_500 = o.speed > 0.0 ? 500.0 / o.speed : 0.0;
  return m;
}

msg::BoatState HeldBoatState(double t, std::uint32_t boat, int seat_count) {
  msg::BoatState m;
  m.boat_id = boat;
  m.t = t;
  m.seat_count = static_cast<std::uint8_t>(seat_count);
  return m;
}

msg::SeatLoads ToMsg(const session::SeatLoadsOut& l, std::uint32_t boat) {
  msg::SeatLoads m;
  m.boat_id = boat;
  m.seat = static_cast<std::uint8_t>(l.seat);
  m.t = l.t;
  m.P_H = {l.Px, l.Py};
  m.Q_H = {0.0, l.Qy};
  m.T_H[0] = {l.Tx, l.Ty};
  m.M_shoulder = l.M_s;
  m.M_hip = l.M_h;
  m.M_knee = l.M_k;
  m.F_handles_total = l.F;
  return m;
}

msg::StrokeMetrics ToMsg(const session::StrokeMetricsOut& s, std::uint32_t boat) {
  const auto& f = s.figures;
  msg::StrokeMetrics m;
  m.boat_id = boat;
  m.seat = static_cast<std::uint8_t>(s.seat);
  m.stroke_index = f.index;
  m.t_catch = f.stroke.t_catch;
  m.rate_spm = f.rate_spm;
  m.drive_time = f.drive_time;
  m.recovery_time = f.recovery_time;
  m.catch_angle = f.stroke.phi_catch;
  m.finish_angle = f.stroke.phi_finish;
  m.peak_force = f.peak_force;
  m.work = f.work;
  m.mean_power = f.mean_power;
  m.lambda = f.lambda_force;
  m.sync_catch_offset = s.catch_offset_ms * 1e-3;
  m.sync_finish_offset = s.finish_offset_ms * 1e-3;
  return m;
}

msg::RaceState ToMsg(const race::RaceStateOut& r, const race::SessionFile& s, std::int64_t t_start_ns) {
  msg::RaceState m;
  m.race_id = RaceNumber(s, r.race_id);
  m.phase = static_cast<std::uint8_t>(r.phase);
  m.t_race = r.t_since_start_s;
  m.race_distance = r.distance_m;
  m.t_start_ns = t_start_ns;
  m.lane_count = static_cast<std::uint8_t>(std::min<std::size_t>(r.lanes.size(), 8));
  for (std::size_t i = 0; i < m.lane_count; ++i) {
    const auto& l = r.lanes[i];
    m.lanes[i].boat_id = BoatNumber(s, l.boat_id);
    m.lanes[i].distance = l.distance;
    m.lanes[i].speed = l.speed;
    m.lanes[i].finished = l.finished;
  }
  for (int lane : r.finish_order) {
    if (lane < 1 || static_cast<std::size_t>(lane) > r.lanes.size()) continue;
    const auto& l = r.lanes[static_cast<std::size_t>(lane - 1)];
    msg::FinishEntry e;
    e.boat_id = BoatNumber(s, l.boat_id);
    e.lane = static_cast<std::uint8_t>(lane);
    e.finish_time = l.finish_time_s;
    m.finish_order.push_back(e);
  }
  return m;
}

}  // namespace crewsim::apps
