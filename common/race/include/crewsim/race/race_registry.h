// Several races at once, keyed by race id: what one race service runs.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "crewsim/race/race_control.h"

namespace crewsim::race {

class RaceRegistry {
 public:
  /// Adds a race; throws if the id exists or the params are invalid.
  RaceControl& Add(RaceParams params);
  /// The race with this id, or nullptr.
  RaceControl* Find(const std::string& race_id);
  const RaceControl* Find(const std::string& race_id) const;
  /// The race with this id; throws if there is none.
  RaceControl& Get(const std::string& race_id);
  void Remove(const std::string& race_id);

  /// Routes a boat's report to every race that has the boat in a lane;
  /// returns the number of races that took it.
  int OnBoatState(const std::string& boat_id, double t, double distance, double speed);
  /// Ticks every race.
  void Tick(double now);
  /// The race a boat is in that is not yet done (its "current" race), or nullptr.
  const RaceControl* ActiveRaceOf(const std::string& boat_id) const;
  /// True if `boat_id` is held by the race it is in (a boat in no active race is not held).
  bool Held(const std::string& boat_id) const;

  std::vector<RaceStateOut> States(double now) const;
  std::vector<std::string> ids() const;
  std::size_t size() const { return races_.size(); }
  /// True when every race is finished or aborted (and there is at least one).
  bool AllDone() const;

 private:
  std::map<std::string, RaceControl> races_;
};

}  // namespace crewsim::race
