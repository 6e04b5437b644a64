#include "crewsim/physics/boat_class.h"

#include <array>
#include <utility>

#include "crewsim/util/check.h"

namespace crewsim::physics {
namespace {

struct ClassInfo {
  BoatClass boat;
  std::string_view name;
  int seats;
  bool sculling;
  bool coxed;
};

constexpr std::array<ClassInfo, 7> kClasses{{
    {BoatClass::k1x, "1x", 1, true, false},
    {BoatClass::k2x, "2x", 2, true, false},
    {BoatClass::k4x, "4x", 4, true, false},
    {BoatClass::k2minus, "2-", 2, false, false},
    {BoatClass::k4minus, "4-", 4, false, false},
    {BoatClass::k4plus, "4+", 4, false, true},
    {BoatClass::k8plus, "8+", 8, false, true},
}};

const ClassInfo& Info(BoatClass boat) {
  for (const auto& c : kClasses) {
    if (c.boat == boat) return c;
  }
  throw Error("unknown BoatClass value");
}

}  // namespace

int SeatCount(BoatClass boat) { return Info(boat).seats; }
bool IsSculling(BoatClass boat) { return Info(boat).sculling; }
bool IsCoxed(BoatClass boat) { return Info(boat).coxed; }
std::string_view BoatClassName(BoatClass boat) { return Info(boat).name; }

BoatClass ParseBoatClass(std::string_view name) {
  for (const auto& c : kClasses) {
    if (c.name == name) return c.boat;
  }
  throw Error(util::StrCat("unknown boat class '", name,
                           "': expected one of 1x, 2x, 4x, 2-, 4-, 4+, 8+"));
}

}  // namespace crewsim::physics
