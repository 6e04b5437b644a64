#include "crewsim/race/race_state_binding.h"

#include "crewsim/util/check.h"

namespace crewsim::race {

void RaceStateBindingParams::validate() const {
  util::RequireInRange("RaceStateBindingParams", "rebind_after_s", rebind_after_s, 0.0, 3600.0, "s");
}

double RaceStateRebindAfterS(double race_state_hz, double speed) {
  util::RequireInRange("RaceStateRebindAfterS", "race_state_hz", race_state_hz, 0.5, 100.0, "Hz");
  util::RequireInRange("RaceStateRebindAfterS", "speed", speed, 0.1, 20.0);
  return 3.0 / (race_state_hz * speed) + 5.0;
}

RaceStateBinding::RaceStateBinding(RaceStateBindingParams params) : p_(params) { p_.validate(); }

bool RaceStateBinding::Accept(std::uint64_t publication, std::int64_t now_ns) {
  if (publication == 0) {
    ++refused_;
    return false;
  }
  if (bound_ != 0 && publication != bound_) {
    const double silent_s = static_cast<double>(now_ns - heard_ns_) * 1e-9;
    if (silent_s < p_.rebind_after_s) {
      ++refused_;
      return false;
    }
    ++rebinds_;
  }
  bound_ = publication;
  heard_ns_ = now_ns;
  ++accepted_;
  return true;
}

}  // namespace crewsim::race
