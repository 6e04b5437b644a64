// Two domains on one host must not meet through a port the kernel hands out.
//
// The CI failure this guards against (2026-12-21): with the standard RTPS port mapping
// (7400 + 250 d + 10 + 2 i), domains from 102 up listen among Linux's ephemeral ports.
// Cyclone DDS binds its transmit socket to an ephemeral port and reads it; when that port
// was where a Fast DDS participant of another domain sends its discovery (its initial peers,
// participant indices 0..49), the two met across domains: an unsecured reader of domain 102
// received a writer of domain 103. The loopback profiles now map every domain below the
// ephemeral range (crewsim/transport/port_mapping.h).
//
// This test makes the collision certain instead of rare: in a network namespace of its own
// it lets the kernel hand out exactly one port, the one where the standard mapping puts
// participant index 1 of domain A, while a Cyclone writer of domain B starts (its transmit
// socket takes that port). A Fast DDS reader of domain A must then hear nothing, while a
// reader of domain B hears the writer (so the writer demonstrably works).
// Domains 82 (A) and 83 (B). Needs root and `ip netns`; skipped with the reason otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <sstream>
#include <string>

#include "crewsim/transport/port_mapping.h"
#include "netns_hosts.h"
#include "transport_test_util.h"

#ifndef CREWSIM_DDS_TOOLS
#error "CREWSIM_DDS_TOOLS must name the crewsim-dds-tools executable"
#endif

namespace crewsim::transport {
namespace {

using crewsim::test::Sh;

class NetNsPorts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "not root: creating a network namespace needs CAP_NET_ADMIN";
    if (Sh("ip netns add " + ns_ + " && ip -n " + ns_ + " link set lo up") != 0) {
      GTEST_SKIP() << "`ip netns add` failed (no CAP_SYS_ADMIN in this container?)";
    }
    created_ = true;
  }
  void TearDown() override {
    if (created_) Sh("ip netns delete " + ns_);
  }
  std::string In() const { return "ip netns exec " + ns_ + " "; }
  std::string ns_ = "csports" + std::to_string(::getpid());
  bool created_ = false;
};

TEST_F(NetNsPorts, ADomainIsNotHeardThroughAPortTheKernelHandsOut) {
  const int a = testing::DomainFor(41, Vendor::kFastDds);
  const int b = testing::DomainFor(41, Vendor::kCycloneDds);
  const PortMapping standard;
  const int port = standard.base + standard.domain_gain * a + standard.d1 + standard.participant_gain * 1;
  const std::string tools = std::string(CREWSIM_DDS_TOOLS) + " ";
  std::ostringstream s;
  s << In() << "sysctl -q -w net.ipv4.ip_local_port_range=\"" << port << " " << port << "\" || exit 90;"
    << In() << tools << "pub rower_sample --dds cyclonedds --domain " << b << " --count 300 --rate 50 & pw=$!;"
    << "for i in $(seq 100); do " << In() << "ss -uln | grep -q 127.0.0.1:" << port
    << " && break; sleep 0.1; done;"
    << In() << "ss -uln | grep -q 127.0.0.1:" << port << " || { kill $pw; exit 91; };"
    << In() << "sysctl -q -w net.ipv4.ip_local_port_range=\"40000 40999\";"
    << In() << tools << "echo rower_sample --dds fastdds --domain " << a << " --count 1 --timeout 4 --quiet & pa=$!;"
    << In() << tools << "echo rower_sample --dds fastdds --domain " << b << " --count 5 --timeout 4 --quiet & pb=$!;"
    << "wait $pa; ra=$?; wait $pb; rb=$?; kill $pw 2>/dev/null; wait $pw;"
    << "echo \"reader of domain " << a << ": exit $ra (1 = heard nothing), reader of domain " << b
    << ": exit $rb\"; [ $ra -eq 1 ] && [ $rb -eq 0 ]";
  const int rc = Sh(s.str());
  ASSERT_NE(rc, 90) << "could not set net.ipv4.ip_local_port_range in the namespace";
  ASSERT_NE(rc, 91) << "the Cyclone writer never took port " << port;
  EXPECT_EQ(rc, 0) << "domain " << a << " heard domain " << b << " through port " << port
                   << ", or the control reader of domain " << b << " heard nothing";
}

}  // namespace
}  // namespace crewsim::transport
