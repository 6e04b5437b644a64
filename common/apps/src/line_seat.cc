#include "line_seat.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>

#include "crewsim/util/check.h"

namespace crewsim::apps {

LineSeatSource::LineSeatSource(const std::string& endpoint, int expected_oars) : line_(expected_oars) {
  const auto colon = endpoint.rfind(':');
  if (endpoint == "-") {
    fd_ = 0;
  } else if (colon != std::string::npos && endpoint.find('/') == std::string::npos) {
    const std::string host = endpoint.substr(0, colon);
    CREWSIM_THROW_UNLESS(host == "127.0.0.1" || host == "localhost" || host.empty(), "line seat '", endpoint,
                         "': the UDP receiver binds to 127.0.0.1 only");
    char* end = nullptr;
    const long port = std::strtol(endpoint.c_str() + colon + 1, &end, 10);
    CREWSIM_THROW_UNLESS(end != endpoint.c_str() + colon + 1 && *end == '\0' && port > 0 && port < 65536,
                         "line seat '", endpoint, "': bad port");
    udp_ = std::make_unique<session::UdpLineReceiver>(static_cast<int>(port));
  } else {
    fd_ = ::open(endpoint.c_str(), O_RDONLY | O_NONBLOCK);
    CREWSIM_THROW_UNLESS(fd_ >= 0, "line seat: cannot open '", endpoint, "'");
    own_fd_ = true;
  }
}

LineSeatSource::~LineSeatSource() {
  if (own_fd_) ::close(fd_);
}

void LineSeatSource::Pump(int timeout_ms) {
  if (udp_) {
    udp_->Poll(timeout_ms, &line_);
  } else if (fd_ >= 0) {
    if (session::PollFdInto(fd_, timeout_ms, &line_) < 0 && own_fd_) {
      ::close(fd_);
      fd_ = -1;
    }
  }
}

bool LineSeatSource::Next(double t_now, session::SourceSample* out) {
  while (line_.Next(t_now, out)) {
    if (t_now < 0.0) {
      ++before_start_;  // held at the start: the rig's warm-up strokes do not move the boat
      continue;
    }
    if (!have_offset_) {
      have_offset_ = true;
      offset_ = t_now - out->rig.t;
    }
    out->rig.t += offset_;
    return true;
  }
  return false;
}

}  // namespace crewsim::apps
