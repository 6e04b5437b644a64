// The crews' boat topics in their partitions, per vendor, with real participants in
// separate processes (security_peer) and a PKI made by crewsim::security: an integrator
// enrolled for crew a cannot create a boat_state, boat_feedback, seat_loads or
// stroke_metrics writer in crew b's partition, the default one or the opponents', nor a
// race_state writer, and its own crew's boat states reach the race service's reader of
// crew.a (not its reader of crew.b); the opponents publish boat_state in their partition
// only, the race service reads it there, a station may not read it. One identity per
// process and domain (Cyclone DDS 0.10, docs/operations.md "Secured sessions").
// Domains 94..97 (two per test, one per vendor).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "crewsim/msg/boat_state.h"
#include "crewsim/msg/race_state.h"
#include "crewsim/msg/seat_loads.h"
#include "crewsim/msg/stroke_metrics.h"
#include "crewsim/util/check.h"
#include "security_test_util.h"

namespace crewsim::security::testing {
namespace {
using transport::Participant;
using transport::Vendor;
using namespace std::chrono_literals;

class SecurityPartitions : public SecuredVendorTest {
 protected:
  SecurityPartitions() : SecuredVendorTest(94, "partitions") {}
  std::string PeerFor(int test_id, const std::string& identity) const {
    return SecuredVendorTest::PeerFor(test_id, identity) + " --topic boat_state";
  }
};

// Writes boat states of `boat` with speed `speed` on `w` for `seconds`, every 20 ms.
void WriteFor(transport::Writer<msg::BoatState>& w, std::uint32_t boat, double speed, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (int i = 0; std::chrono::steady_clock::now() < end; ++i) {
    msg::BoatState b{};
    b.boat_id = boat;
    b.t = 0.02 * i;
    b.speed = speed;
    w.write(b);
    std::this_thread::sleep_for(20ms);
  }
}

TEST_P(SecurityPartitions, SecurityIntegratorEnrolledForOneCrewCannotPublishIntoAnother) {
  Participant integrator(Secured(0, "integrator-a"));
  for (const std::string part : {"crew.b", "", "opponents"}) {
    EXPECT_THROW(integrator.create_writer<msg::BoatState>("boat_state", In("boat_state", part)), Error) << part;
    EXPECT_THROW(integrator.create_writer<msg::BoatState>("boat_feedback", In("boat_feedback", part)), Error)
        << part;
    EXPECT_THROW(integrator.create_writer<msg::SeatLoads>("seat_loads", In("seat_loads", part)), Error) << part;
    EXPECT_THROW(integrator.create_writer<msg::StrokeMetrics>("stroke_metrics", In("stroke_metrics", part)), Error)
        << part;
  }
  EXPECT_THROW(integrator.create_writer<msg::RaceState>(), Error) << "only the race service publishes race_state";
  EXPECT_NO_THROW(integrator.create_writer<msg::SeatLoads>("seat_loads", In("seat_loads", "crew.a")));
  EXPECT_NO_THROW(integrator.create_writer<msg::StrokeMetrics>("stroke_metrics", In("stroke_metrics", "crew.a")));
  auto own = integrator.create_writer<msg::BoatState>("boat_state", In("boat_state", "crew.a"));
  Peer race_b(PeerFor(0, "race") + " --partition crew.b --read");
  Peer race_a(PeerFor(0, "race") + " --partition crew.a --read --count 4.5");
  WriteFor(*own, 1, 4.5, kPeerSeconds + 1.0);
  const std::string a = race_a.Result(), b = race_b.Result();
  EXPECT_GE(PeerField(a, "received"), 50) << "the race service must get its crew's boat states: " << a;
  EXPECT_EQ(PeerField(a, "counted"), PeerField(a, "received")) << a;
  EXPECT_EQ(PeerField(b, "created"), 1) << b;
  EXPECT_EQ(PeerField(b, "received"), 0) << "crew a's boat states reached the reader of crew.b: " << b;
  EXPECT_EQ(PeerField(b, "matched_writers"), 0) << b;
}

TEST_P(SecurityPartitions, SecurityOpponentsPublishBoatStateOnlyInTheirPartition) {
  Participant opponents(Secured(1, "opponents"));
  for (const std::string part : {"crew.a", ""}) {
    EXPECT_THROW(opponents.create_writer<msg::BoatState>("boat_state", In("boat_state", part)), Error) << part;
  }
  EXPECT_THROW(opponents.create_writer<msg::SeatLoads>("seat_loads", In("seat_loads", "opponents")), Error);
  auto own = opponents.create_writer<msg::BoatState>("boat_state", In("boat_state", "opponents"));
  Peer race(PeerFor(1, "race") + " --partition opponents --read --count 5.5");
  Peer station(PeerFor(1, "station-a-1") + " --partition opponents --read");
  WriteFor(*own, 3, 5.5, kPeerSeconds + 1.0);
  const std::string r = race.Result(), st = station.Result();
  EXPECT_GE(PeerField(r, "received"), 50) << "the race service must get the opponents' boat states: " << r;
  EXPECT_EQ(PeerField(r, "counted"), PeerField(r, "received")) << r;
  EXPECT_EQ(PeerField(st, "created"), 0) << "a station may not read boat_state: " << st;
}

INSTANTIATE_TEST_SUITE_P(Vendors, SecurityPartitions, ::testing::ValuesIn(BuiltVendors()), VendorParamName);

}  // namespace
}  // namespace crewsim::security::testing
