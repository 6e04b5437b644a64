// The one place where the session and race structs (plain C++, no DDS) are
// converted to and from the DDS messages crewsim::msg::* (idl/*.idl).
//
// Boats are numbered on DDS (SessionCrew::number / OpponentSpec::number,
// 1-based in file order, crews first); races by their position in the
// session file (1-based). The station id of a rower sample is the writer id
// of the station's DDS writer (header.writer_id), its sequence number the
// writer's header.seq, so the integrator's seat claims and the readers' gap
// counts use the same numbers.
#pragma once

#include <cstdint>
#include <string>

#include "crewsim/msg/boat_state.h"
#include "crewsim/msg/race_state.h"
#include "crewsim/msg/rower_sample.h"
#include "crewsim/msg/seat_loads.h"
#include "crewsim/msg/stroke_metrics.h"
#include "crewsim/race/opponents.h"
#include "crewsim/race/race_control.h"
#include "crewsim/race/session_file.h"
#include "crewsim/session/integrator_core.h"
#include "crewsim/session/station_core.h"

namespace crewsim::apps {

/// DDS boat number of a crew or opponent id; throws crewsim::Error if unknown.
std::uint32_t BoatNumber(const race::SessionFile& s, const std::string& boat_id);
/// The crew or opponent id of a DDS boat number; "" if unknown.
std::string BoatIdOf(const race::SessionFile& s, std::uint32_t number);
/// DDS race number (1-based position in the file); throws if unknown.
std::uint32_t RaceNumber(const race::SessionFile& s, const std::string& race_id);

/// Rower sample. theta is not carried by the IDL (RowerSample has no trunk
/// angle): the receiver gets NaN ("not measured", the paper's upright rule).
msg::RowerSample ToMsg(const session::RowerSampleOut& s, std::uint32_t boat);
/// The integrator's view of a received sample: station id = writer id, seq = header seq.
session::RowerSampleOut FromMsg(const msg::RowerSample& m, const std::string& crew);

msg::BoatState ToMsg(const session::BoatStateOut& b, std::uint32_t boat);
/// An opponent's state (race time t) with every seat absent.
msg::BoatState ToMsg(const race::OpponentState& o, std::uint32_t boat);
/// A boat held at the start line at race time t (distance 0, speed 0).
msg::BoatState HeldBoatState(double t, std::uint32_t boat, int seat_count);

/// Per-seat loads: P = (Px, Py), Q = (0, Qy) (the seat force has no measured
/// x part), T[0] = (Tx, Ty) is the seat's summed oarlock force (T[1] = 0).
msg::SeatLoads ToMsg(const session::SeatLoadsOut& l, std::uint32_t boat);
msg::StrokeMetrics ToMsg(const session::StrokeMetricsOut& m, std::uint32_t boat);

/// Race state; lanes' boat ids as DDS numbers, the finish order by lane.
msg::RaceState ToMsg(const race::RaceStateOut& r, const race::SessionFile& s, std::int64_t t_start_ns);

}  // namespace crewsim::apps
