#include "crewsim/race/race_registry.h"

#include "crewsim/util/check.h"

namespace crewsim::race {

RaceControl& RaceRegistry::Add(RaceParams params) {
  const std::string id = params.id;
  CREWSIM_THROW_UNLESS(races_.count(id) == 0, "race registry: race '", id, "' already exists");
  return races_.emplace(id, RaceControl(std::move(params))).first->second;
}

RaceControl* RaceRegistry::Find(const std::string& race_id) {
  auto it = races_.find(race_id);
  return it == races_.end() ? nullptr : &it->second;
}

const RaceControl* RaceRegistry::Find(const std::string& race_id) const {
  auto it = races_.find(race_id);
  return it == races_.end() ? nullptr : &it->second;
}

RaceControl& RaceRegistry::Get(const std::string& race_id) {
  RaceControl* r = Find(race_id);
  CREWSIM_THROW_UNLESS(r != nullptr, "race registry: no race '", race_id, "'");
  return *r;
}

void RaceRegistry::Remove(const std::string& race_id) { races_.erase(race_id); }

int RaceRegistry::OnBoatState(const std::string& boat_id, double t, double distance, double speed) {
  int n = 0;
  for (auto& [id, r] : races_) n += r.OnBoatState(boat_id, t, distance, speed) ? 1 : 0;
  return n;
}

void RaceRegistry::Tick(double now) {
  for (auto& [id, r] : races_) r.Tick(now);
}

const RaceControl* RaceRegistry::ActiveRaceOf(const std::string& boat_id) const {
  for (const auto& [id, r] : races_)
    if (!r.done() && r.LaneOf(boat_id) != 0) return &r;
  return nullptr;
}

bool RaceRegistry::Held(const std::string& boat_id) const {
  const RaceControl* r = ActiveRaceOf(boat_id);
  return r != nullptr && r->held();
}

std::vector<RaceStateOut> RaceRegistry::States(double now) const {
  std::vector<RaceStateOut> out;
  for (const auto& [id, r] : races_) out.push_back(r.State(now));
  return out;
}

std::vector<std::string> RaceRegistry::ids() const {
  std::vector<std::string> out;
  for (const auto& [id, r] : races_) out.push_back(id);
  return out;
}

bool RaceRegistry::AllDone() const {
  if (races_.empty()) return false;
  for (const auto& [id, r] : races_)
    if (!r.done()) return false;
  return true;
}

}  // namespace crewsim::race
