// Reader and writer status counters, and the sequence-gap tracker (Apex.AI
// performance_test style: the writer stamps seq per writer; the reader counts gaps).
#pragma once

#include <cstdint>
#include <unordered_map>

namespace crewsim::transport {

struct ReaderStatus {
  uint64_t samples = 0;           ///< samples delivered to this reader
  uint64_t lost = 0;              ///< sequence numbers never seen between first and highest, per writer
  uint64_t reordered = 0;         ///< samples that arrived after a higher seq of the same writer
  uint64_t duplicates = 0;        ///< samples whose seq was already seen
  uint64_t deadline_missed = 0;   ///< requested-deadline-missed events (total count)
  uint64_t liveliness_changes = 0;///< liveliness-changed events (alive or not-alive transitions)
  int alive_writers = 0;          ///< writers currently alive (last liveliness event)
  int matched_writers = 0;        ///< writers currently matched
  uint64_t writers_seen = 0;      ///< distinct writer ids seen in sample headers
};

struct WriterStatus {
  uint64_t written = 0;           ///< samples written
  uint64_t deadline_missed = 0;   ///< offered-deadline-missed events
  uint64_t liveliness_lost = 0;   ///< liveliness-lost events
  int matched_readers = 0;        ///< readers currently matched
};

/// Counts losses from (writer_id, seq) pairs. lost = sum over writers of
/// (highest - first + 1 - distinct received); robust to reordering across instances.
/// Duplicate detection keeps a 64-sample window below the highest seq per writer.
class SequenceTracker {
 public:
  /// Records one sample. seq starts at 1 for each writer.
  void record(uint64_t writer_id, uint64_t seq);
  uint64_t lost() const;
  uint64_t reordered() const { return reordered_; }
  uint64_t duplicates() const { return duplicates_; }
  uint64_t writers() const { return writers_.size(); }

 private:
  struct PerWriter {
    uint64_t first = 0;
    uint64_t highest = 0;
    uint64_t received = 0;
    uint64_t window = 0;  ///< bit i: seq (highest - i) seen
  };
  std::unordered_map<uint64_t, PerWriter> writers_;
  uint64_t reordered_ = 0;
  uint64_t duplicates_ = 0;
};

}  // namespace crewsim::transport
