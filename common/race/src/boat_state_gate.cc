#include "crewsim/race/boat_state_gate.h"

#include <algorithm>
#include <cmath>

#include "crewsim/util/check.h"

namespace crewsim::race {

void BoatStateGateParams::validate() const {
  constexpr const char* kObj = "BoatStateGateParams";
  util::RequireInRange(kObj, "v_max", v_max, 1.0, 100.0, "m/s");
  util::RequireInRange(kObj, "margin", margin, 0.0, 1000.0, "m");
  util::RequireInRange(kObj, "max_lead_s", max_lead_s, 0.0, 3600.0, "s");
  util::RequireInRange(kObj, "rebind_after_s", rebind_after_s, 0.0, 3600.0, "s");
}

const char* BoatStateVerdictName(BoatStateVerdict v) {
  switch (v) {
    case BoatStateVerdict::kAccepted: return "accepted";
    case BoatStateVerdict::kNonFinite: return "non_finite";
    case BoatStateVerdict::kForeignPublication: return "foreign_publication";
    case BoatStateVerdict::kTimeAhead: return "time_ahead";
    case BoatStateVerdict::kImplausibleJump: return "implausible_jump";
    case BoatStateVerdict::kCount: break;
  }
  return "?";
}

std::uint64_t BoatStateCounts::refused() const {
  std::uint64_t n = 0;
  for (std::size_t i = 1; i < by_verdict.size(); ++i) n += by_verdict[i];
  return n;
}

BoatStateGate::BoatStateGate(BoatStateGateParams params) : p_(params) { p_.validate(); }

BoatStateVerdict BoatStateGate::Judge(const Boat& b, std::uint64_t publication, double t_race, double distance,
                                      double speed, double race_now_s, double session_now_s) const {
  if (!std::isfinite(t_race) || !std::isfinite(distance) || !std::isfinite(speed)) {
    return BoatStateVerdict::kNonFinite;
  }
  const bool silent = session_now_s - b.heard_s > p_.rebind_after_s;
  if (b.bound && publication != b.publication && !silent) return BoatStateVerdict::kForeignPublication;
  if (t_race > race_now_s + p_.max_lead_s) return BoatStateVerdict::kTimeAhead;
  // From the last accepted state (a stale one, t <= t_last, is race control's to ignore),
  // or for the first from the start line at the start signal.
  const double t0 = b.have_last ? b.t_last : 0.0;
  const double d0 = b.have_last ? b.d_last : 0.0;
  const double reach = d0 + p_.v_max * std::max(0.0, t_race - t0) + p_.margin;
  if (distance > reach) return BoatStateVerdict::kImplausibleJump;
  return BoatStateVerdict::kAccepted;
}

BoatStateVerdict BoatStateGate::Check(const std::string& boat, std::uint64_t publication, double t_race,
                                      double distance, double speed, double race_now_s, double session_now_s) {
  Boat& b = boats_[boat];
  const BoatStateVerdict v = Judge(b, publication, t_race, distance, speed, race_now_s, session_now_s);
  ++counts_.by_verdict[static_cast<std::size_t>(v)];
  ++b.counts.by_verdict[static_cast<std::size_t>(v)];
  if (v != BoatStateVerdict::kAccepted) return v;
  b.bound = true;
  b.publication = publication;
  b.heard_s = session_now_s;
  if (!b.have_last || t_race > b.t_last) {
    b.have_last = true;
    b.t_last = t_race;
    b.d_last = distance;
  }
  return v;
}

std::map<std::string, BoatStateGate::Binding> BoatStateGate::Save() const {
  std::map<std::string, Binding> out;
  for (const auto& [id, b] : boats_) {
    if (b.bound) out[id] = {b.publication, b.t_last, b.d_last};
  }
  return out;
}

void BoatStateGate::Restore(const std::map<std::string, Binding>& bindings, double session_now_s) {
  for (const auto& [id, x] : bindings) {
    Boat& b = boats_[id];
    b.bound = true;
    b.publication = x.publication;
    b.heard_s = session_now_s;
    b.have_last = true;
    b.t_last = x.t_last;
    b.d_last = x.d_last;
  }
}

std::uint64_t BoatStateGate::bound(const std::string& boat) const {
  const auto it = boats_.find(boat);
  return it == boats_.end() || !it->second.bound ? 0 : it->second.publication;
}

BoatStateCounts BoatStateGate::counts(const std::string& boat) const {
  const auto it = boats_.find(boat);
  return it == boats_.end() ? BoatStateCounts{} : it->second.counts;
}

}  // namespace crewsim::race
