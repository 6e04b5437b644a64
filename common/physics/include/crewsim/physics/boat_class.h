// Racing boat classes (World Rowing): seats, sculling or sweep, coxswain.
#pragma once

#include <string>
#include <string_view>

namespace crewsim::physics {

enum class BoatClass { k1x, k2x, k4x, k2minus, k4minus, k4plus, k8plus };

/// Number of rowing seats (the coxswain is not a seat).
int SeatCount(BoatClass boat);
/// True for sculling boats (two oars a seat), false for sweep (one oar a seat).
bool IsSculling(BoatClass boat);
/// True when the class carries a coxswain (a passive mass in the hull).
bool IsCoxed(BoatClass boat);
/// "1x", "2x", "4x", "2-", "4-", "4+", "8+".
std::string_view BoatClassName(BoatClass boat);
/// Parses the names above; throws crewsim::Error naming the accepted values.
BoatClass ParseBoatClass(std::string_view name);

}  // namespace crewsim::physics
