// DDS Security per vendor with real participants in separate processes (security_peer)
// and a PKI made by crewsim::security (the code of `crewsim pki init`): an enrolled pair
// exchanges samples; an unsecured participant and one with an identity of another CA
// discover, read and publish nothing; a station enrolled for one crew cannot publish
// into another crew's partition; a reader-only identity cannot create a writer.
// One identity per process and domain: Cyclone DDS 0.10's access control holds one
// local permissions document per domain (docs/operations.md, "Secured sessions").
// Domains 100..109 and 118..119 (two per test, one per vendor).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "crewsim/msg/boat_state.h"
#include "crewsim/msg/rower_sample.h"
#include "crewsim/util/check.h"
#include "security_test_util.h"

namespace crewsim::security::testing {
namespace {
using transport::Participant;
using transport::Vendor;
using namespace std::chrono_literals;

class SecurityTransport : public SecuredVendorTest {
 protected:
  SecurityTransport() : SecuredVendorTest(100, "transport") {}
};

TEST_P(SecurityTransport, SecurityEnrolledPairExchangesEncryptedSamples) {
  Participant integrator(Secured(0, "integrator-a"));
  auto r = integrator.create_reader<msg::RowerSample>("rower_sample", In("rower_sample", "crew.a"));
  Peer station(PeerFor(0, "station-a-1") + " --partition crew.a --write 100");
  ASSERT_TRUE(r->wait_for_samples(5, 15s)) << station.Result();
  const std::string res = station.Result();
  EXPECT_EQ(PeerField(res, "created"), 1) << res;
  EXPECT_EQ(PeerField(res, "matched_readers"), 1) << res;
  EXPECT_EQ(r->take()->F_handle[0], 100.0);
}

TEST_P(SecurityTransport, SecurityUnenrolledParticipantDiscoversReadsAndPublishesNothing) {
  Participant integrator(Secured(1, "integrator-a"));
  auto r = integrator.create_reader<msg::RowerSample>("rower_sample", In("rower_sample", "crew.a"));
  Peer station(PeerFor(1, "station-a-1") + " --partition crew.a --write 100");
  // Two unenrolled processes: they find each other (so they can discover at all) and
  // nothing of the secured session.
  Peer bad_writer(PeerFor(1, "intruder-w", "-") + " --partition crew.a --write 5000");
  Peer bad_reader(PeerFor(1, "intruder-r", "-") + " --partition crew.a --read --count 100");
  int max_writers = 0;
  const auto got = Collect(*r, std::chrono::duration<double>(kPeerSeconds), &max_writers);
  const std::string bw = bad_writer.Result(), br = bad_reader.Result(), ok = station.Result();
  ASSERT_FALSE(got.empty()) << "the enrolled pair must work for the test to mean anything: " << ok;
  for (const auto& s : got) ASSERT_EQ(s.F_handle[0], 100.0) << "a sample of the unenrolled writer got in";
  EXPECT_EQ(max_writers, 1) << "only the enrolled station may match";
  EXPECT_EQ(PeerField(ok, "matched_readers"), 1) << "the station matched an unenrolled reader: " << ok;
  EXPECT_EQ(PeerField(bw, "matched_readers"), 1) << "the unenrolled writer matched more than its fellow: " << bw;
  EXPECT_EQ(PeerField(br, "matched_writers"), 1) << "the unenrolled reader matched more than its fellow: " << br;
  EXPECT_GT(PeerField(br, "received"), 0) << "the unenrolled pair must work for the test to mean anything: " << br;
  EXPECT_EQ(PeerField(br, "counted"), 0) << "the unenrolled reader got the station's samples: " << br;
}

TEST_P(SecurityTransport, SecurityIdentityOfAnotherCaMatchesNothing) {
  TempDir other("other-ca");
  MakePki(other.str());  // the same names under another session CA
  Participant integrator(Secured(2, "integrator-a"));
  auto r = integrator.create_reader<msg::RowerSample>("rower_sample", In("rower_sample", "crew.a"));
  Peer forged(PeerFor(2, "station-a-1", other.str()) + " --partition crew.a --write 100");
  int max_writers = 0;
  const auto got = Collect(*r, std::chrono::duration<double>(kPeerSeconds), &max_writers);
  const std::string res = forged.Result();
  EXPECT_EQ(PeerField(res, "created"), 1) << res;
  EXPECT_EQ(PeerField(res, "matched_readers"), 0) << res;
  EXPECT_TRUE(got.empty()) << "a station of another CA reached the session's integrator";
  EXPECT_EQ(max_writers, 0);
}

TEST_P(SecurityTransport, SecurityStationEnrolledForOneCrewCannotPublishIntoAnother) {
  Participant station(Secured(3, "station-a-1"));
  EXPECT_THROW(station.create_writer<msg::RowerSample>("rower_sample", In("rower_sample", "crew.b")), Error);
  EXPECT_THROW(station.create_writer<msg::RowerSample>("rower_sample", In("rower_sample", "")), Error)
      << "the default partition is not its crew's either";
  EXPECT_THROW(station.create_writer<msg::BoatState>(), Error) << "a station publishes rower samples only";
  auto own = station.create_writer<msg::RowerSample>("rower_sample", In("rower_sample", "crew.a"));
  Peer crew_b(PeerFor(3, "integrator-b") + " --partition crew.b --read");
  Peer crew_a(PeerFor(3, "integrator-a") + " --partition crew.a --read --expect 5");
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(kPeerSeconds + 1.0);
  for (int i = 0; std::chrono::steady_clock::now() < end; ++i) {
    msg::RowerSample s;
    s.boat_id = 1;
    s.F_handle = {100.0, 0.0};
    own->write(s);
    std::this_thread::sleep_for(20ms);
  }
  const std::string a = crew_a.Result(), b = crew_b.Result();
  EXPECT_GE(PeerField(a, "received"), 5) << "its own crew's integrator must get the samples: " << a;
  EXPECT_EQ(PeerField(b, "received"), 0) << "crew b's integrator received crew a's samples: " << b;
  EXPECT_EQ(PeerField(b, "matched_writers"), 0) << b;
}

TEST_P(SecurityTransport, SecurityReaderOnlyIdentityCannotWrite) {
  Participant recorder(Secured(4, "recorder"));
  EXPECT_THROW(recorder.create_writer<msg::BoatState>(), Error);
  EXPECT_THROW(recorder.create_writer<msg::RowerSample>("rower_sample", In("rower_sample", "crew.b")), Error);
  auto r = recorder.create_reader<msg::RowerSample>("rower_sample", In("rower_sample", "crew.b"));
  Peer gateway(PeerFor(4, "gateway") + " --partition crew.b --write 300");
  Peer station(PeerFor(4, "station-b-1") + " --partition crew.b --write 100");
  int max_writers = 0;
  const auto got = Collect(*r, std::chrono::duration<double>(kPeerSeconds), &max_writers);
  const std::string g = gateway.Result();
  const std::string st = station.Result();
  EXPECT_EQ(PeerField(g, "created"), 0) << "the gateway created a writer: " << g;
  ASSERT_FALSE(got.empty()) << "the recorder reads what it may: " << st;
  for (const auto& s : got) EXPECT_EQ(s.F_handle[0], 100.0);
}

// A permissions document changed after signing (a station granting itself boat_state):
// the signature no longer verifies and the participant is refused at creation.
TEST_P(SecurityTransport, SecurityTamperedPermissionsRefuseTheParticipant) {
  const auto files = SecurityFilesFor(pki_.str(), "station-a-1");
  std::string doc;
  {
    std::ifstream in(files.permissions);
    std::ostringstream text;
    text << in.rdbuf();
    doc = text.str();
  }
  const auto at = doc.find("<topic>rower_sample</topic>");
  ASSERT_NE(at, std::string::npos);
  doc.replace(at, 27, "<topic>boat_state</topic>  ");
  std::ofstream(files.permissions, std::ios::trunc) << doc;
  EXPECT_THROW(Participant p(Secured(9, "station-a-1")), Error);
}

INSTANTIATE_TEST_SUITE_P(Vendors, SecurityTransport, ::testing::ValuesIn(BuiltVendors()), VendorParamName);

}  // namespace
}  // namespace crewsim::security::testing
