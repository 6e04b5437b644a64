#include "crewsim/physics/crew_sync.h"

#include <cmath>
#include <limits>

#include "crewsim/util/check.h"

namespace crewsim::physics {

void CrewSyncParams::validate(std::size_t n_seats) const {
  CREWSIM_THROW_UNLESS(stroke_seat < n_seats, "CrewSyncParams.stroke_seat = ", stroke_seat,
                       ": must be < the number of seats ", n_seats);
  util::RequireInRange("CrewSyncParams", "max_offset", max_offset, 1e-3, 2.0, "s");
}

EventSync MatchEvents(const std::vector<double>& events, const std::vector<double>& reference,
                      double max_offset) {
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  // Nearest reference for each event (two pointers, both sorted).
  std::vector<std::size_t> match(events.size(), kNone);
  std::vector<double> offset(events.size(), 0.0);
  std::size_t j = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (reference.empty()) break;
    while (j + 1 < reference.size() &&
           std::abs(reference[j + 1] - events[i]) <= std::abs(reference[j] - events[i])) {
      ++j;
    }
    const double d = events[i] - reference[j];
    if (std::abs(d) <= max_offset) {
      match[i] = j;
      offset[i] = d;
    }
  }
  // One-to-one: events sharing a reference are consecutive; keep the nearest.
  for (std::size_t i = 1; i < events.size(); ++i) {
    if (match[i] == kNone || match[i] != match[i - 1]) continue;
    if (std::abs(offset[i]) < std::abs(offset[i - 1])) {
      match[i - 1] = kNone;
    } else {
      match[i] = match[i - 1];
      match[i - 1] = kNone;
      offset[i] = offset[i - 1];
    }
  }
  EventSync s;
  double mean = 0.0, m2 = 0.0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (match[i] == kNone) {
      ++s.n_unmatched;
      continue;
    }
    ++s.n_matched;
    const double v = offset[i] * 1e3;  // ms
    const double dv = v - mean;
    mean += dv / static_cast<double>(s.n_matched);
    m2 += dv * (v - mean);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.mean_ms = s.n_matched > 0 ? mean : nan;
  s.std_ms = s.n_matched > 1 ? std::sqrt(m2 / static_cast<double>(s.n_matched - 1)) : nan;
  s.n_reference_missed = reference.size() - s.n_matched;
  return s;
}

std::vector<SeatSync> ComputeCrewSync(const std::vector<std::vector<Stroke>>& seat_strokes,
                                      const CrewSyncParams& params) {
  params.validate(seat_strokes.size());
  const auto times = [](const std::vector<Stroke>& strokes, double Stroke::*field) {
    std::vector<double> t;
    t.reserve(strokes.size());
    for (const Stroke& s : strokes) {
      CREWSIM_THROW_UNLESS(t.empty() || s.*field > t.back(),
                           "ComputeCrewSync: strokes must be in time order");
      t.push_back(s.*field);
    }
    return t;
  };
  const auto& ref = seat_strokes[params.stroke_seat];
  const auto ref_catch = times(ref, &Stroke::t_catch);
  const auto ref_finish = times(ref, &Stroke::t_finish);
  std::vector<SeatSync> out;
  out.reserve(seat_strokes.size());
  for (const auto& strokes : seat_strokes) {
    SeatSync s;
    s.catches = MatchEvents(times(strokes, &Stroke::t_catch), ref_catch, params.max_offset);
    s.finishes = MatchEvents(times(strokes, &Stroke::t_finish), ref_finish, params.max_offset);
    out.push_back(s);
  }
  return out;
}

}  // namespace crewsim::physics
