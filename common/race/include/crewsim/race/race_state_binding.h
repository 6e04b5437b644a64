// Whose race_state a process believes (issue 16, "Trust"). Without DDS Security any
// participant on the domain can publish a race_state with a start time of its choice;
// a station, an integrator, the opponents and the gateway therefore bind race_state to
// the first publication they hear (the DDS writer's GUID from the sample info,
// transport::SampleOrigin, as a 64-bit key: the app hands it in) and refuse, and count,
// the samples of every other publication while the bound one is heard. Once the bound
// publication has been silent for rebind_after_s (a race service killed and started
// again from its checkpoint has a new GUID), the next sample binds again, as the race
// service's BoatStateGate does for boats. In a secured session the permissions already
// let only the `race` identity publish race_state (docs/operations.md "Secured
// sessions"); the binding changes nothing there. Nothing here is DDS.
#pragma once

#include <cstdint>

namespace crewsim::race {

struct RaceStateBindingParams {
  /// Wall seconds of silence of the bound publication before another may bind. The
  /// default (5 s) is above twice the slowest race_state period (0.5 Hz, session_file.h)
  /// at speed 1; an app sets RaceStateRebindAfterS(race_state_hz, speed).
  double rebind_after_s = 5.0;
  void validate() const;
};

/// rebind_after_s for a race service publishing at `race_state_hz` (session rates) at
/// `speed` (the session's time factor): three periods of its publication plus 5 s. The
/// 5 s are for a loaded host: a race service starved for a second or two must not hand
/// the binding to an outsider.
/// A restarted race service is believed that much later; its race keeps its start time,
/// so the processes lose nothing but its phase changes in that window.
double RaceStateRebindAfterS(double race_state_hz, double speed);

class RaceStateBinding {
 public:
  explicit RaceStateBinding(RaceStateBindingParams params = {});

  /// One race_state sample of `publication` (its key; 0 = no origin, refused) heard at
  /// wall time `now_ns`. True: believe it (and it is the bound publication from now).
  bool Accept(std::uint64_t publication, std::int64_t now_ns);

  /// The bound publication (0: none yet).
  std::uint64_t bound() const { return bound_; }
  std::uint64_t accepted() const { return accepted_; }
  /// Samples of another publication while the bound one was heard (or with no origin).
  std::uint64_t refused() const { return refused_; }
  /// How often a silent binding was replaced (the first binding is not counted).
  std::uint64_t rebinds() const { return rebinds_; }

 private:
  RaceStateBindingParams p_;
  std::uint64_t bound_ = 0;
  std::int64_t heard_ns_ = 0;  // wall time of the bound publication's latest sample
  std::uint64_t accepted_ = 0, refused_ = 0, rebinds_ = 0;
};

}  // namespace crewsim::race
