// End-to-end: a 1x whose seat is a live rig on the line protocol over UDP
// (`source: line`, `line: 127.0.0.1:PORT`). The test is the rig: it rows a
// synthetic rower and sends each sample as a datagram in real time, stamped
// with the rig's own clock (0 at its first sample, long before the start).
// The station drops the warm-up before the start, rebases the rig clock to
// the race clock at the first sample after it, and publishes; the boat races.
#include <sys/socket.h>
#include <netinet/in.h>
#include <arpa/inet.h>
#include <unistd.h>

#include <atomic>

#include "e2e_harness.h"
#include "crewsim/sim/crew_builder.h"
#include "crewsim/session/station_sources.h"

namespace crewsim::e2e {
namespace {

TEST(E2eLineSeat, UdpRigRowsASingle) {
  const int port = 41000 + ::getpid() % 20000;
  const std::string yaml = "session: e2e-line\n"
                           "dds: {vendor: cyclonedds, domain: 163, network: loopback}\n"
                           "rates: {seat_sample_hz: 100, boat_state_hz: 100, race_state_hz: 10}\n"
                           "crews:\n"
                           "  - id: solo\n"
                           "    boat: 1x\n"
                           "    seats:\n"
                           "      - {name: R, height_m: 1.85, mass_kg: 82, source: line, line: \"127.0.0.1:" +
                           std::to_string(port) + "\"}\n"
                           "opponents:\n"
                           "  - {id: slow, kind: pace, split_500m_s: 250}\n"
                           "races:\n"
                           "  - {id: heat, distance_m: 30, countdown_s: 3, lanes: [solo, slow], dnf_timeout_s: 5, max_duration_s: 40}\n";
  std::atomic<bool> stop{false};
  std::thread rig([&] {
    const config::CrewConfig crew = config::DefaultCrew(physics::BoatClass::k1x);
    const auto model = sim::BuildCrewInputs(crew, {}).model;
    session::SyntheticStationSource src(sim::SeatSyntheticParams(crew, 0, {}), sim::SeatSyntheticRig(*model, 0));
    src.SetBoatSpeed(3.5);  // open loop: a typical 1x speed for the blade-slip law
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    auto send = [&](const std::string& s) {
      ::sendto(fd, s.data(), s.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    };
    const auto t0 = std::chrono::steady_clock::now();
    session::SourceSample smp;
    for (long k = 0; !stop.load() && k < 8000; ++k) {
      std::this_thread::sleep_until(t0 + std::chrono::milliseconds(10 * k));
      if (k % 100 == 0) send("CREWSIM-RIG 1 oars=2 mode=force theta=0\n");  // a rig repeats its header
      while (src.Next(0.01 * static_cast<double>(k), &smp)) {
        char line[256];
        std::snprintf(line, sizeof line, "S %.6f %.6f %.6f %.6f %.3f %.6f %.6f %.3f\n", smp.rig.t, smp.rig.x_SF,
                      smp.rig.phi[0], smp.rig.alpha[0], smp.rig.F[0], smp.rig.phi[1], smp.rig.alpha[1], smp.rig.F[1]);
        send(line);
      }
    }
    ::close(fd);
  });
  const SessionRun run = RunSession("line", yaml, 163, transport::Vendor::kCycloneDds, {}, 90.0);
  stop = true;
  rig.join();
  EXPECT_FALSE(run.timed_out);
  EXPECT_EQ(run.exit_code, 0);
  const auto order = FinishOrder(run);
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0], "solo");
  EXPECT_GT(run.Counter("station/solo/1", "line_before_start"), 100);  // warm-up while held
  // The rig starts before the station binds its port: it misses the first header, and the
  // samples up to the next (repeated once a second) are "sample before the header" errors.
  EXPECT_LE(run.Counter("station/solo/1", "parse_errors"), 101);
  EXPECT_GT(run.Counter("integrator/solo", "accepted"), 500);
  EXPECT_EQ(run.samples_status.lost, 0u);
  ExpectLoadsForEverySeat(run, "solo");
}

}  // namespace
}  // namespace crewsim::e2e
