// Integrator checkpoints (checkpoint.h).
#include "checkpoint.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "crewsim/util/check.h"

namespace crewsim::apps {

namespace {
constexpr const char* kMagic = "crewsim-integrator-checkpoint 1";
}

std::string IntegratorCheckpointPath(const std::string& dir, const std::string& crew) {
  return (std::filesystem::path(dir) / (crew + ".ckpt")).string();
}

bool SaveIntegratorCheckpoint(const std::string& path, const IntegratorCheckpoint& c, std::string* why) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) {
    *why = util::StrCat("cannot write ", tmp, ": ", std::strerror(errno));
    return false;
  }
  const physics::HullState& h = c.point.hull;
  const int n = std::fprintf(f, "%s\nsession %s\ncrew %s\nt_start_ns %lld\nt %.17g\nhull %.17g %.17g %.17g %.17g %.17g %.17g\n",
                             kMagic, c.session.c_str(), c.crew.c_str(), static_cast<long long>(c.t_start_ns),
                             c.point.t, h.X, h.Y, h.psi, h.X_dot, h.Y_dot, h.psi_dot);
  const bool ok = n > 0 && std::fflush(f) == 0;
  if (std::fclose(f) != 0 || !ok) {
    *why = util::StrCat("writing ", tmp, " failed: ", std::strerror(errno));
    std::remove(tmp.c_str());
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    *why = util::StrCat("cannot rename ", tmp, " to ", path, ": ", std::strerror(errno));
    return false;
  }
  return true;
}

std::optional<IntegratorCheckpoint> LoadIntegratorCheckpoint(const std::string& path, const std::string& session,
                                                             const std::string& crew, std::int64_t t_start_ns,
                                                             std::string* why) {
  why->clear();
  std::ifstream in(path);
  if (!in.good()) return std::nullopt;  // none: a fresh start
  std::string magic, key;
  IntegratorCheckpoint c;
  long long t0 = 0;
  std::getline(in, magic);
  physics::HullState& h = c.point.hull;
  const bool parsed = magic == kMagic && (in >> key >> c.session) && key == "session" && (in >> key >> c.crew) &&
                      key == "crew" && (in >> key >> t0) && key == "t_start_ns" && (in >> key >> c.point.t) &&
                      key == "t" && (in >> key >> h.X >> h.Y >> h.psi >> h.X_dot >> h.Y_dot >> h.psi_dot) &&
                      key == "hull";
  if (!parsed) {
    *why = path + " is not an integrator checkpoint (damaged?): starting the boat afresh";
    return std::nullopt;
  }
  c.t_start_ns = t0;
  if (c.session != session || c.crew != crew || c.t_start_ns != t_start_ns) {
    *why = util::StrCat(path, " is from another race (session ", c.session, ", crew ", c.crew, ", start ", c.t_start_ns,
                        " ns): starting the boat afresh");
    return std::nullopt;
  }
  for (double v : {c.point.t, h.X, h.Y, h.psi, h.X_dot, h.Y_dot, h.psi_dot}) {
    if (!std::isfinite(v)) {
      *why = path + " holds a non-finite value: starting the boat afresh";
      return std::nullopt;
    }
  }
  return c;
}

}  // namespace crewsim::apps
