// GatewayApp: the coach console over HTTP (apps.h): ConsoleState from the session's
// topics, served by HttpServer as a page, /state.json and an event stream.
#include <cstdio>
#include <string>

#include "app_util.h"
#include "console_page.h"
#include "console_state.h"
#include "crewsim/util/check.h"
#include "http_server.h"
#include "status_beacon.h"

namespace crewsim::apps {

GatewayApp::GatewayApp(AppOptions o, std::string http_address, double rate_hz)
    : o_(std::move(o)), http_address_(std::move(http_address)), rate_hz_(rate_hz) {}

void ParseHostPort(const std::string& address, std::string* host, int* port) {
  const auto colon = address.rfind(':');
  CREWSIM_THROW_UNLESS(colon != std::string::npos && colon > 0 && colon + 1 < address.size(), "gateway: --http '",
                       address, "': want HOST:PORT, e.g. 127.0.0.1:8080");
  *host = address.substr(0, colon);
  const std::string p = address.substr(colon + 1);
  char* end = nullptr;
  const long v = std::strtol(p.c_str(), &end, 10);
  CREWSIM_THROW_UNLESS(*end == '\0' && v >= 0 && v <= 65535, "gateway: --http '", address, "': port '", p,
                       "' is not in 0..65535");
  *port = static_cast<int>(v);
}

int GatewayApp::Run() {
  o_.validate();
  util::RequireInRange("gateway", "--rate", rate_hz_, 0.5, 50.0, "Hz");
  std::string host;
  int port = 0;
  ParseHostPort(http_address_, &host, &port);
  const race::SessionFile s = race::LoadSessionFile(o_.session_path);
  ConsoleState state(s);
  transport::Participant p(MakeParticipantConfig(s, o_, "gateway"));
  auto boats = p.create_reader<msg::BoatState>([&](const msg::BoatState& b) { state.OnBoat(b); });
  auto races = p.create_reader<msg::RaceState>([&](const msg::RaceState& r) { state.OnRace(r); });
  auto strokes = p.create_reader<msg::StrokeMetrics>([&](const msg::StrokeMetrics& m) { state.OnStroke(m); });
  auto statuses = p.create_reader<msg::Status>([&](const msg::Status& st) { state.OnStatus(st); });
  const double lease_s = transport::Participant::TopicQos("status").lease_duration;
  HttpServer server(host, port, [&](const std::string& path) -> HttpResponse {
    if (path == "/" || path == "/index.html") return {200, "text/html; charset=utf-8", ConsolePageHtml()};
    if (path == "/state.json") return {200, "application/json", state.Json(transport::NowNs(), lease_s)};
    return {404, "text/plain; charset=utf-8", "not found: the console is at /, its data at /state.json\n"};
  });
  std::printf("gateway: coach console at http://%s:%d/ (data: /state.json, stream: /events)\n", host.c_str(),
              server.port());
  std::fflush(stdout);
  StatusBeacon beacon(p, "gateway", "gateway", [&] {
    return "http port " + std::to_string(server.port()) + ", " + std::to_string(server.sse_clients()) + " viewers";
  });
  beacon.SetState(msg::kProcRunning);
  const auto period_ns = static_cast<std::int64_t>(1e9 / rate_hz_);
  std::int64_t next = transport::NowNs();
  std::uint64_t events = 0;
  while (!stopping()) {
    next += period_ns;
    SleepUntilNs(next, this);
    if (server.sse_clients() > 0) {
      server.Broadcast(state.Json(transport::NowNs(), lease_s));
      ++events;
    }
  }
  beacon.SetState(msg::kProcStopping);
  std::printf("counters: gateway requests=%llu events=%llu\n", static_cast<unsigned long long>(server.requests()),
              static_cast<unsigned long long>(events));
  std::fflush(stdout);
  return 0;
}

}  // namespace crewsim::apps
