// Small helpers shared by the Cyclone DDS backend (internal; not a public header).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>

#include "crewsim/util/check.h"

namespace crewsim::transport::cyclonedds {

/// Throws crewsim::Error("<what...>: <Cyclone return code text>") when rc < 0; returns rc.
template <typename... Args>
int32_t CheckRc(int32_t rc, const Args&... what) {
  if (rc < 0) {
    throw Error(util::StrCat("Cyclone DDS: ", what..., ": ", dds_strretcode(rc), " (", rc, ")"));
  }
  return rc;
}

/// Converts a neutral duration in seconds (0 = infinite, the Qos convention) to
/// a Cyclone duration in ns.
dds_duration_t ToDuration(double seconds);

/// Marks this thread as inside one of our own Cyclone writer calls (create, write,
/// dispose, delete). Cyclone delivers to a reader of the same process synchronously
/// inside those calls, so a reader's data listener that sees the mark hands the take
/// to the reader's own thread instead of running user callbacks on the writer's.
class LocalWriteScope {
 public:
  LocalWriteScope() { ++depth(); }
  ~LocalWriteScope() { --depth(); }
  LocalWriteScope(const LocalWriteScope&) = delete;
  LocalWriteScope& operator=(const LocalWriteScope&) = delete;
  static bool active() { return depth() > 0; }

 private:
  static int& depth() {
    thread_local int d = 0;
    return d;
  }
};

/// Owns a dds_qos_t.
struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

}  // namespace crewsim::transport::cyclonedds
