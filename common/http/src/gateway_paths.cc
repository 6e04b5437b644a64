#include "crewsim/http/gateway_paths.h"

#include <cctype>

namespace crewsim::http {

std::optional<RigPath> ParseRigPath(const std::string& path) {
  if (path.rfind("/rig/", 0) != 0) return std::nullopt;
  const auto slash = path.find('/', 5);
  if (slash == std::string::npos || slash == 5) return std::nullopt;
  RigPath r;
  r.crew = path.substr(5, slash - 5);
  std::size_t end = slash + 1;
  while (end < path.size() && end < slash + 3 && std::isdigit(static_cast<unsigned char>(path[end]))) ++end;
  if (end == slash + 1) return std::nullopt;
  for (std::size_t k = slash + 1; k < end; ++k) r.seat = 10 * r.seat + (path[k] - '0');
  r.suffix = path.substr(end);
  if (r.suffix != "" && r.suffix != ".json" && r.suffix != "/events") return std::nullopt;
  return r;
}

}  // namespace crewsim::http
