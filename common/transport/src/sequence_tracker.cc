#include "crewsim/transport/status.h"

namespace crewsim::transport {

void SequenceTracker::record(uint64_t writer_id, uint64_t seq) {
  auto [it, inserted] = writers_.try_emplace(writer_id);
  PerWriter& w = it->second;
  if (inserted) {
    w.first = seq;
    w.highest = seq;
    w.received = 1;
    w.window = 1;
    return;
  }
  if (seq > w.highest) {
    const uint64_t shift = seq - w.highest;
    w.window = shift >= 64 ? 1 : ((w.window << shift) | 1);
    w.highest = seq;
    ++w.received;
    return;
  }
  const uint64_t back = w.highest - seq;
  if (back < 64 && (w.window & (uint64_t{1} << back)) != 0) {
    ++duplicates_;
    return;
  }
  if (back < 64) w.window |= uint64_t{1} << back;
  ++reordered_;
  ++w.received;
  if (seq < w.first) w.first = seq;
}

uint64_t SequenceTracker::lost() const {
  uint64_t lost = 0;
  for (const auto& [id, w] : writers_) {
    const uint64_t span = w.highest - w.first + 1;
    if (span > w.received) lost += span - w.received;
  }
  return lost;
}

}  // namespace crewsim::transport
