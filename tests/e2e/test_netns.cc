// Multi-host end-to-end: three network namespaces (hosts a, b, c, each with its
// own address) joined by veth pairs to a bridge in a fourth, as in
// tests/transport/test_netns.cc. Host a runs the race service, the opponents
// and the stations; host b the integrator; host c a display subscriber
// (crewsim-dds-tools echo boat_state). Session network profile `lan`
// (multicast discovery). The crew can only finish if its samples crossed a->b
// and its boat states b->a; host c must receive boat states.
// Needs root and `ip netns`; otherwise skipped with the reason printed.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "e2e_harness.h"

#ifndef CREWSIM_DDS_TOOLS
#error "CREWSIM_DDS_TOOLS must name the crewsim-dds-tools executable"
#endif

namespace crewsim::e2e {
namespace {

constexpr const char* kSubnet = "10.231.9.";  // only inside the namespaces this test creates

int Sh(const std::string& script) {
  const int rc = std::system(("bash -c '" + script + "'").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 255;
}

class E2eNetNs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (::geteuid() != 0) {
      skip_ = "not root: creating network namespaces needs CAP_NET_ADMIN";
      return;
    }
    if (Sh("command -v ip >/dev/null && ip netns list >/dev/null 2>&1") != 0) {
      skip_ = "`ip netns` is not available";
      return;
    }
    prefix_ = "cse2e" + std::to_string(::getpid());
    std::ostringstream s;
    s << "set -e; ip netns add " << Ns("sw") << "; ip -n " << Ns("sw") << " link add br0 type bridge;"
      << " ip -n " << Ns("sw") << " link set br0 type bridge mcast_snooping 0;"
      << " ip -n " << Ns("sw") << " link set br0 up;";
    int host = 1;
    for (const char* h : {"a", "b", "c"}) {
      s << " ip netns add " << Ns(h) << ";"
        << " ip -n " << Ns(h) << " link add eth0 type veth peer name p" << h << " netns " << Ns("sw") << ";"
        << " ip -n " << Ns("sw") << " link set p" << h << " master br0 up;"
        << " ip -n " << Ns(h) << " addr add " << kSubnet << host << "/24 dev eth0;"
        << " ip -n " << Ns(h) << " link set eth0 multicast on up;"
        << " ip -n " << Ns(h) << " link set lo up;"
        << " ip -n " << Ns(h) << " route add 224.0.0.0/4 dev eth0;";
      ++host;
    }
    if (Sh(s.str()) != 0) {
      skip_ = "could not create the namespaces (no CAP_SYS_ADMIN in this container?)";
      TearDownTestSuite();
      return;
    }
    if (Sh("ip netns exec " + Ns("a") + " timeout 3 bash -c \"echo >/dev/tcp/" + kSubnet + "3/9\" 2>&1 | grep -q refused") != 0) {
      skip_ = "namespaces created but the bridge does not forward";
    }
  }
  static void TearDownTestSuite() {
    if (prefix_.empty()) return;
    Sh("for n in sw a b c; do ip netns del " + prefix_ + "$n 2>/dev/null; done; true");
  }
  void SetUp() override {
    if (!skip_.empty()) {
      std::printf("skipped: %s\n", skip_.c_str());
      GTEST_SKIP() << skip_;
    }
  }
  static std::string Ns(const std::string& h) { return prefix_ + h; }
  static std::string prefix_, skip_;
};
std::string E2eNetNs::prefix_;
std::string E2eNetNs::skip_;

std::string SessionYaml(int domain) {
  return "session: e2e-netns\n"
         "dds: {vendor: fastdds, domain: " + std::to_string(domain) + ", network: lan}\n"
         "rates: {seat_sample_hz: 100, boat_state_hz: 50, race_state_hz: 10}\n"
         "crews:\n"
         "  - id: duo\n"
         "    boat: 2x\n"
         "    seats:\n"
         "      - {name: A, height_m: 1.80, mass_kg: 78}\n"
         "      - {name: B, height_m: 1.88, mass_kg: 86}\n"
         "opponents:\n"
         "  - {id: slow, kind: pace, split_500m_s: 200}\n"
         "races:\n"
         "  - {id: heat, distance_m: 50, countdown_s: 4, lanes: [duo, slow], dnf_timeout_s: 5, max_duration_s: 60}\n";
}

TEST_F(E2eNetNs, StationsIntegratorSubscriberOnThreeHosts) {
  const int domain = 165;
  // The recorder in the test process is on the host's loopback: it sees nothing (another
  // network); the checks use the processes' own output.
  const SessionRun run = RunSession(
      "netns", SessionYaml(domain), domain, transport::Vendor::kFastDds, [&](std::vector<race::ProcessSpec>& specs) {
        for (auto& s : specs) {
          const std::string host = s.name.rfind("integrator", 0) == 0 ? "b" : "a";
          s.argv.insert(s.argv.begin(), {"ip", "netns", "exec", Ns(host)});
        }
        specs.push_back({"display",
                         {"ip", "netns", "exec", Ns("c"), CREWSIM_DDS_TOOLS, "echo", "boat_state", "--dds", "fastdds",
                          "--domain", std::to_string(domain), "--profile", "lan", "--count", "200", "--timeout", "60",
                          "--quiet"},
                         false});
      },
      90.0);
  for (const auto& l : run.lines) {
    if (l.rfind("display", 0) == 0 || l.find("counters:") != std::string::npos) std::printf("%s\n", l.c_str());
  }
  EXPECT_FALSE(run.timed_out);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_FALSE(run.Lines("race", "duo finished in").empty()) << "the crew finished: samples a->b, states b->a";
  EXPECT_FALSE(run.Lines("race", "slow finished in").empty());
  EXPECT_GT(run.Counter("integrator/duo", "accepted"), 1000);
  EXPECT_EQ(run.Counter("integrator/duo", "late_dropped"), 0);
  RemoveDir(run);
}

}  // namespace
}  // namespace crewsim::e2e
