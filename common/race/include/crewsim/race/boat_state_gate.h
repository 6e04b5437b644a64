// Who may move a boat in the race service, and how far (issue 16, "no single sample
// may rewrite a race"). Without DDS Security any participant on the domain can
// publish a boat_state for any boat; the race service therefore
//  * binds each boat to the first publication (the DDS writer's GUID from the sample
//    info, transport::SampleOrigin, as a 64-bit key) that sent it a valid state and
//    refuses states of every other publication while the bound one is heard; once the
//    bound publication has been silent for rebind_after_s (an integrator that crashed
//    and was restarted has a new GUID), the next valid state binds again;
//  * refuses a state whose race distance grows faster than a boat can row: more than
//    v_max * dt + margin past the boat's last accepted state (dt in race time);
//    the first state of a boat is measured from the start line at the start signal;
//  * refuses a state stamped more than max_lead_s ahead of race control's own clock
//    (a far-future time would otherwise make every real state "stale"), and one with a
//    non-finite time, distance or speed.
// Every refusal is counted by reason; nothing here is DDS (the app hands in the key).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

namespace crewsim::race {

struct BoatStateGateParams {
  /// Fastest plausible boat speed, m/s: above every class's best 2000 m average (men's
  /// eight 5:18.68 = 6.27 m/s, World Rowing best times) and the fastest sprint speeds
  /// of an eight (about 7 m/s); docs/operations.md "Failure behaviour".
  double v_max = 8.0;
  /// Slack on top of v_max * dt, m: a state published a few ms apart, a restarted
  /// integrator's checkpoint (at most 0.25 s old at 6 m/s = 1.5 m).
  double margin = 2.0;
  /// A state's race time may lead race control's clock by at most this, s (clock
  /// offsets between hosts, the race loop's own tick period).
  double max_lead_s = 2.0;
  /// Session seconds of silence of the bound publication before another may bind.
  double rebind_after_s = 2.0;
  void validate() const;
};

enum class BoatStateVerdict { kAccepted = 0, kNonFinite, kForeignPublication, kTimeAhead, kImplausibleJump, kCount };
/// "accepted", "non_finite", "foreign_publication", "time_ahead", "implausible_jump".
const char* BoatStateVerdictName(BoatStateVerdict v);

/// Refusals by reason (indexed by BoatStateVerdict; kAccepted counts accepted states).
struct BoatStateCounts {
  std::array<std::uint64_t, static_cast<std::size_t>(BoatStateVerdict::kCount)> by_verdict{};
  std::uint64_t operator[](BoatStateVerdict v) const { return by_verdict[static_cast<std::size_t>(v)]; }
  std::uint64_t refused() const;
};

class BoatStateGate {
 public:
  explicit BoatStateGate(BoatStateGateParams params = {});

  /// One boat state of `boat` from `publication`: race time t_race (s since the start
  /// signal), distance (m from its start position), speed (m/s); `race_now_s` is race
  /// control's race time and `session_now_s` its session clock (for the rebinding).
  /// Accepted states update the boat's binding and its last state.
  BoatStateVerdict Check(const std::string& boat, std::uint64_t publication, double t_race, double distance,
                         double speed, double race_now_s, double session_now_s);

  /// What the gate keeps of one boat across a race service's restart (race_checkpoint.h).
  struct Binding {
    std::uint64_t publication = 0;
    double t_last = 0.0, d_last = 0.0;  ///< its last accepted state
  };
  /// Every bound boat's binding.
  std::map<std::string, Binding> Save() const;
  /// Takes bindings up again, each as if heard at `session_now_s` (the rebinding waits
  /// rebind_after_s from then for a restarted integrator).
  void Restore(const std::map<std::string, Binding>& bindings, double session_now_s);

  /// The publication `boat` is bound to (0: none yet).
  std::uint64_t bound(const std::string& boat) const;
  const BoatStateCounts& counts() const { return counts_; }
  /// Counts of one boat.
  BoatStateCounts counts(const std::string& boat) const;
  const BoatStateGateParams& params() const { return p_; }

 private:
  struct Boat {
    std::uint64_t publication = 0;
    bool bound = false;
    double heard_s = 0.0;  // session time of its latest accepted state
    bool have_last = false;
    double t_last = 0.0, d_last = 0.0;
    BoatStateCounts counts;
  };
  BoatStateVerdict Judge(const Boat& b, std::uint64_t publication, double t_race, double distance, double speed,
                         double race_now_s, double session_now_s) const;

  BoatStateGateParams p_;
  std::map<std::string, Boat> boats_;
  BoatStateCounts counts_;
};

}  // namespace crewsim::race
