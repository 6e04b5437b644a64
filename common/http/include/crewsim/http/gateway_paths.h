// The gateway's URL scheme for a rig's display: /rig/CREW/SEAT (the page), /rig/CREW/SEAT.json
// (its data) and /rig/CREW/SEAT/events (its event stream). Parsed here, apart from the
// gateway's DDS side, so the fuzzer reaches it through the HTTP server.
#pragma once

#include <optional>
#include <string>

namespace crewsim::http {

struct RigPath {
  std::string crew;    ///< the crew id, as in the session file (not empty, no '/')
  int seat = 0;        ///< 1 = bow; one or two digits
  std::string suffix;  ///< "", ".json" or "/events"
};

/// The rig display `path` (percent-decoded, without the query) names, or nullopt.
std::optional<RigPath> ParseRigPath(const std::string& path);

}  // namespace crewsim::http
