// The e2e tests' side of `crewsim gateway`: a free loopback port, plain HTTP/1.1 requests
// over a real socket, and the gateway added to a session's processes (test_gateway.cc,
// test_hostile.cc).
#pragma once

#include <string>
#include <vector>

#include "crewsim/race/launcher.h"
#include "http_client.h"

namespace crewsim::e2e {

using test::Body;
using test::Exchange;
using test::FreePort;

inline std::string Get(int port, const std::string& path, const std::string& method = "GET") {
  return Exchange(port, method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", 5.0);
}

// Adds `crewsim gateway --http 127.0.0.1:PORT` with the race service's session flags.
inline void AddGateway(std::vector<race::ProcessSpec>& specs, int port) {
  for (const auto& s : specs) {
    if (s.name != "race") continue;
    race::ProcessSpec g = s;
    g.name = "gateway";
    g.terminal = false;
    g.argv[1] = "gateway";
    // The race service's own flags (its checkpoint) are not the gateway's.
    for (auto it = g.argv.begin(); it != g.argv.end();) {
      it = *it == "--checkpoint-dir" && it + 1 != g.argv.end() ? g.argv.erase(it, it + 2) : it + 1;
    }
    g.argv.insert(g.argv.end(), {"--http", "127.0.0.1:" + std::to_string(port)});
    specs.insert(specs.begin(), g);
    return;
  }
}

}  // namespace crewsim::e2e
