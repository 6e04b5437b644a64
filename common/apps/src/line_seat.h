// A live rig on the line protocol (docs/services.md, version 1) as a station
// source on the race clock. The rig stamps samples with its own clock; the
// station rebases them: the first sample heard at or after the start is put
// at the race time it arrived, later ones keep the rig's spacing. Samples
// before the start (the rower warming up while the boat is held) are dropped
// and counted.
//
// Endpoints (`line:` of a seat): "host:port" with host 127.0.0.1 or
// localhost (UDP; the receiver binds to 127.0.0.1 only), "-" (stdin), or the
// path of a device or FIFO.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "crewsim/session/line_protocol.h"

namespace crewsim::apps {

class LineSeatSource final : public session::StationSource {
 public:
  LineSeatSource(const std::string& endpoint, int expected_oars);
  ~LineSeatSource() override;
  LineSeatSource(const LineSeatSource&) = delete;
  LineSeatSource& operator=(const LineSeatSource&) = delete;

  /// Reads what has arrived (waits at most timeout_ms).
  void Pump(int timeout_ms);
  int n_oars() const override { return line_.n_oars(); }
  bool Next(double t_now, session::SourceSample* out) override;
  bool finished() const override { return line_.finished(); }
  std::uint64_t parse_errors() const override { return line_.parse_errors(); }
  std::string last_parse_error() const override { return line_.last_parse_error(); }
  std::uint64_t before_start() const { return before_start_; }
  int udp_port() const { return udp_ ? udp_->port() : 0; }

 private:
  session::LineProtocolSource line_;
  std::unique_ptr<session::UdpLineReceiver> udp_;
  int fd_ = -1;
  bool own_fd_ = false;
  bool have_offset_ = false;
  double offset_ = 0.0;
  std::uint64_t before_start_ = 0;
};

}  // namespace crewsim::apps
