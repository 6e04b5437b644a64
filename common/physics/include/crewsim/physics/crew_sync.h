// Crew synchronisation: each seat's catches and finishes against the stroke
// seat's. Offsets are positive when a seat is later than the stroke seat.
//
// Matching: each seat event (catch or finish) is paired with the nearest
// event of the same kind of the reference (stroke) seat; pairs further apart
// than max_offset are unmatched, and when two seat events pick the same
// reference event only the nearer is kept (one-to-one). O(strokes) per seat.
#pragma once

#include <cstddef>
#include <vector>

#include "crewsim/physics/stroke_segmentation.h"

namespace crewsim::physics {

struct CrewSyncParams {
  /// Index of the reference seat in the seat list (the stroke seat).
  std::size_t stroke_seat = 0;
  /// s, largest |offset| still counted as the same catch/finish: a quarter of
  /// the 1.25 s cycle at 48 spm.
  double max_offset = 0.3;

  /// Throws crewsim::Error naming the field, bound and value.
  void validate(std::size_t n_seats) const;
};

/// Offsets of one seat's catches or finishes against the stroke seat.
struct EventSync {
  double mean_ms = 0.0;              ///< ms, mean offset (NaN if none matched).
  double std_ms = 0.0;               ///< ms, sample std of the offsets (NaN if < 2).
  std::size_t n_matched = 0;         ///< seat events paired with a reference event.
  std::size_t n_unmatched = 0;       ///< seat events with no reference event in range.
  std::size_t n_reference_missed = 0;  ///< reference events no seat event paired with.
};

struct SeatSync {
  EventSync catches;
  EventSync finishes;
};

/// Per seat (in input order; the stroke seat gets zero offsets), the catch and
/// finish timing against the stroke seat. seat_strokes[i] are seat i's strokes in time order.
std::vector<SeatSync> ComputeCrewSync(const std::vector<std::vector<Stroke>>& seat_strokes,
                                      const CrewSyncParams& params = {});

/// Matches sorted `events` to sorted `reference` times (s) as described above.
EventSync MatchEvents(const std::vector<double>& events, const std::vector<double>& reference,
                      double max_offset);

}  // namespace crewsim::physics
