// Validity per vendor, with real participants in separate processes (security_peer) as in
// test_security_transport.cc: an identity of the session's CA whose certificate has
// expired, or whose signed permissions grant has ended, cannot join: it discovers, reads
// and publishes nothing to the enrolled pair, which goes on exchanging samples. The
// expired material is made by crewsim::security itself (an enrolment in the past,
// CertOptions::enrolled_at_s; a grant with a <validity> in the past, signed by the CA).
// Each test prints what the expired peers did (refused when creating the participant, or
// created and matched nothing): docs/operations.md, "Secured sessions".
// Domains 90..93 (two per test, one per vendor; unused by any other test: the domains
// 245..249 first meant for these are past the 0..230 every participant takes).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "crewsim/msg/rower_sample.h"
#include "crewsim/security/documents.h"
#include "crewsim/security/pki.h"
#include "crewsim/security/session_identities.h"
#include "security_test_util.h"

namespace crewsim::security::testing {
namespace {
using transport::Participant;
using transport::Vendor;
using namespace std::chrono_literals;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::int64_t Now() { return static_cast<std::int64_t>(std::time(nullptr)); }

// The rights of session identity `like` under another name.
Identity Renamed(const std::string& like, const std::string& name) {
  for (Identity id : SessionIdentities(TwoCrewSession())) {
    if (id.name != like) continue;
    id.name = name;
    return id;
  }
  throw Error("no session identity " + like);
}

// Replaces `id`'s permissions in `pki` by a grant valid [from_s, to_s], signed by the CA.
void Regrant(const std::string& pki, const Identity& id, std::int64_t from_s, std::int64_t to_s) {
  const KeyPair ca{Read(pki + "/ca.pem"), Read(pki + "/ca.key.pem")};
  const Grant g{id.name, SubjectName(id.name), id.publish, id.subscribe, XsDateTime(from_s), XsDateTime(to_s)};
  const std::string xml = PermissionsXml(g);
  std::ofstream(pki + "/" + id.name + "/permissions.xml", std::ios::trunc) << xml;
  std::ofstream(pki + "/" + id.name + "/permissions.p7s", std::ios::trunc) << SignSmime(ca, xml);
}

// How an expired peer ended, for the log and docs: refused at creation or isolated.
std::string Outcome(const std::string& line) {
  if (line.rfind("peer: error", 0) == 0) return "refused when creating the participant: " + line;
  if (PeerField(line, "created") == 0) return "participant created, reader/writer refused: " + line;
  return "participant and endpoints created: " + line;
}

class SecurityValidity : public SecuredVendorTest {
 protected:
  SecurityValidity() : SecuredVendorTest(90, "validity") {}
  // Identities "expired-w" (a crew-a station's rights) and "expired-r" (crew a's
  // integrator's) enrolled by `enrol` (which makes them expired one way or another), then
  // the enrolled pair (integrator-a here, station-a-1 a peer) and the expired pair
  // started together; checks that the expired pair joined nothing.
  template <class Enrol>
  void ExpectExpiredPairIsolated(int test_id, Enrol enrol) {
    const Identity w = Renamed("station-a-1", "expired-w"), r = Renamed("integrator-a", "expired-r");
    enrol(w);
    enrol(r);
    Participant integrator(Secured(test_id, "integrator-a"));
    auto reader = integrator.create_reader<msg::RowerSample>("rower_sample", In("rower_sample", "crew.a"));
    Peer station(PeerFor(test_id, "station-a-1") + " --partition crew.a --write 100");
    Peer bad_writer(PeerFor(test_id, w.name) + " --partition crew.a --write 5000");
    Peer bad_reader(PeerFor(test_id, r.name) + " --partition crew.a --read --count 100");
    int max_writers = 0;
    const auto got = Collect(*reader, std::chrono::duration<double>(kPeerSeconds), &max_writers);
    const std::string bw = bad_writer.Result(), br = bad_reader.Result(), ok = station.Result();
    std::cout << "expired writer: " << Outcome(bw) << "expired reader: " << Outcome(br)
              << "the expired writer's whole output (the plugin's reason):\n"
              << bad_writer.Output();
    ASSERT_FALSE(got.empty()) << "the enrolled pair must work for the test to mean anything: " << ok;
    for (const auto& sample : got) ASSERT_EQ(sample.F_handle[0], 100.0) << "a sample of the expired writer got in";
    EXPECT_EQ(max_writers, 1) << "only the enrolled station may match";
    EXPECT_EQ(PeerField(ok, "matched_readers"), 1) << "the station matched the expired reader: " << ok;
    EXPECT_LE(PeerField(bw, "matched_readers"), 0) << "the expired writer matched a reader: " << bw;
    EXPECT_LE(PeerField(br, "matched_writers"), 0) << "the expired reader matched a writer: " << br;
    EXPECT_LE(PeerField(br, "received"), 0) << "the expired reader got samples: " << br;
  }
};

// Certificates of an enrolment 30 days ago valid for 10 (ended 20 days ago); the grant
// is valid (re-signed for now +- 1 day), so only the certificate is out of date.
TEST_P(SecurityValidity, SecurityExpiredCertificateCannotJoin) {
  ExpectExpiredPairIsolated(0, [this](const Identity& id) {
    CertOptions past;
    past.days = 10;
    past.enrolled_at_s = Now() - 30 * kSecondsPerDay;
    EnrollIdentity(pki_.str(), id, past);
    ASSERT_LT(NotAfterOf(Read(pki_.str() + "/" + id.name + "/cert.pem")), Now());
    Regrant(pki_.str(), id, Now() - kSecondsPerDay, Now() + kSecondsPerDay);
  });
}

// A valid certificate, and a grant that ended ten days ago (valid from 30 days ago).
// Control first: the same regrant with a window around now is accepted, so the refusal
// is the grant's validity and not the regranted document.
TEST_P(SecurityValidity, SecurityEndedPermissionsCannotJoin) {
  const Identity control = Renamed("station-a-1", "regranted");
  EnrollIdentity(pki_.str(), control);
  Regrant(pki_.str(), control, Now() - kSecondsPerDay, Now() + kSecondsPerDay);
  Peer ok(PeerFor(1, control.name) + " --partition crew.a --write 1 --seconds 0.2");
  const std::string res = ok.Result();
  ASSERT_EQ(PeerField(res, "created"), 1) << "a regrant valid now must be accepted: " << res << ok.Output();
  ExpectExpiredPairIsolated(1, [this](const Identity& id) {
    EnrollIdentity(pki_.str(), id);
    Regrant(pki_.str(), id, Now() - 30 * kSecondsPerDay, Now() - 10 * kSecondsPerDay);
  });
}

INSTANTIATE_TEST_SUITE_P(Vendors, SecurityValidity, ::testing::ValuesIn(BuiltVendors()), VendorParamName);

}  // namespace
}  // namespace crewsim::security::testing
