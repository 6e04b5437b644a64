// The `status` heartbeat of a session process, seen by a monitoring reader in this
// test (the deployed QoS of deploy/qos/topics.yaml): a `crewsim station` process
// waiting for its race's start beats once a second with its role, pid, state and
// note; a hung process (SIGSTOP) loses its writer's liveliness within the 3 s
// lease and regains it when it runs again (SIGCONT); a clean stop (SIGTERM) sends
// kProcStopping before the process exits 0. `crewsim status --watch` shows the
// station starting, then silent while it is stopped. A writer here that waits for the
// station's acknowledgments (it reads race_state) times out while it is stopped.
// Per vendor, each on its own domain.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "crewsim/msg/race_state.h"
#include "e2e_harness.h"
#include "crewsim/msg/status.h"
#include "crewsim/transport/participant.h"

#ifndef CREWSIM_EXE
#error "CREWSIM_EXE must name the crewsim executable"
#endif

extern char** environ;

namespace crewsim::e2e {
namespace {

using std::chrono::seconds;

std::string SessionYaml(int domain) {
  return "session: status\n"
         "dds: {vendor: fastdds, domain: " + std::to_string(domain) + ", network: loopback}\n" +
         std::string(DuoCrewYaml()) + "races:\n  - {id: heat, distance_m: 500, lanes: [duo]}\n";
}

/// A child process that is always reaped: SIGKILL on destruction if still running.
class Child {
 public:
  explicit Child(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (::posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  /// The exit status after `sig`, or -1 if it has not exited within `timeout`.
  int SignalAndWait(int sig, seconds timeout) {
    ::kill(pid_, sig);
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        reaped_ = true;
        return st;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

class StatusMonitor {
 public:
  StatusMonitor(transport::Vendor vendor, int domain) {
    transport::ParticipantConfig pc;
    pc.vendor = vendor;
    pc.domain_id = domain;
    pc.name = "e2e-status-monitor";
    p_ = std::make_unique<transport::Participant>(pc);
    r_ = p_->create_reader<msg::Status>([this](const msg::Status& s) {
      std::lock_guard<std::mutex> l(mu_);
      seen_.push_back(s);
      cv_.notify_all();
    });
    r_->set_status_callback([this](transport::StatusEvent e, int64_t alive) {
      if (e != transport::StatusEvent::kLivelinessChanged) return;
      std::lock_guard<std::mutex> l(mu_);
      alive_ = static_cast<int>(alive);
      cv_.notify_all();
    });
  }
  ~StatusMonitor() {
    r_.reset();
    p_.reset();
  }
  /// Waits until `pred(samples, alive writers)` holds; false on timeout.
  bool WaitFor(seconds timeout, const std::function<bool(const std::vector<msg::Status>&, int)>& pred) {
    std::unique_lock<std::mutex> l(mu_);
    return cv_.wait_for(l, timeout, [&] { return pred(seen_, alive_); });
  }
  transport::Participant& participant() { return *p_; }
  std::vector<msg::Status> Seen() {
    std::lock_guard<std::mutex> l(mu_);
    return seen_;
  }

 private:
  std::unique_ptr<transport::Participant> p_;
  std::unique_ptr<transport::Reader<msg::Status>> r_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<msg::Status> seen_;
  int alive_ = 0;
};

void CheckHeartbeatAndLiveliness(transport::Vendor vendor, int domain) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("crewsim_e2e_status_" + std::to_string(domain) + "_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << SessionYaml(domain);
  const std::shared_ptr<void> remove_file(nullptr, [path](void*) {  // also when an ASSERT ends the test
    std::error_code ec;
    std::filesystem::remove(path, ec);
  });
  StatusMonitor mon(vendor, domain);
  // No race service runs: the station waits for a start that never comes, beating.
  Child station({CREWSIM_EXE, "station", "--session", path.string(), "--crew", "duo", "--seat", "1", "--dds",
                 std::string(transport::VendorName(vendor))});
  ASSERT_GT(station.pid(), 0);
  const auto pid = static_cast<std::uint32_t>(station.pid());
  auto from_station = [pid](const std::vector<msg::Status>& v) {
    std::vector<msg::Status> out;
    for (const auto& s : v) {
      if (s.pid == pid) out.push_back(s);
    }
    return out;
  };

  // Two heartbeats, about a second apart, alive.
  ASSERT_TRUE(mon.WaitFor(seconds(20), [&](const auto& v, int alive) {
    return from_station(v).size() >= 2 && alive >= 1;
  })) << "no two heartbeats from the station (pid " << pid << ")";
  {
    const auto beats = from_station(mon.Seen());
    const msg::Status& s = beats.back();
    EXPECT_EQ(s.process.rfind("station-duo-1@", 0), 0u) << s.process;
    EXPECT_EQ(s.role, "station");
    EXPECT_EQ(s.state, msg::kProcStarting);
    EXPECT_EQ(s.detail, "crew duo seat 1: waiting for the start");
    EXPECT_GT(s.uptime, beats.front().uptime);
    EXPECT_GT(s.header.seq, beats.front().header.seq);
  }

  // The station reads race_state (reliable, durable): a writer here waits until the
  // station has acknowledged, and times out while the station is stopped. A race
  // the station is not in, so it only stores the state.
  auto race_w = mon.participant().create_writer<msg::RaceState>();
  ASSERT_TRUE(race_w->wait_for_readers(1, seconds(10)));
  msg::RaceState other_race{};
  other_race.race_id = 999;
  race_w->write(other_race);
  EXPECT_TRUE(race_w->wait_for_acknowledgments(seconds(10))) << "a running reader did not acknowledge";

  // The operator's console: `crewsim status --watch` started while the station runs
  // shows it starting, then silent while it is stopped (its output is read below).
  const std::string console_cmd = std::string(CREWSIM_EXE) + " status --domain " + std::to_string(domain) +
                                  " --dds " + std::string(transport::VendorName(vendor)) +
                                  " --wait 2 --watch --timeout 7 2>&1";
  FILE* console = ::popen(console_cmd.c_str(), "r");
  ASSERT_NE(console, nullptr);
  std::this_thread::sleep_for(seconds(4));  // its first tables (after 2 s, then each second) have the running station

  // Hung: no heartbeat and, within the 3 s lease (plus slack for a loaded host),
  // not alive.
  ::kill(station.pid(), SIGSTOP);
  const auto t_stop = std::chrono::steady_clock::now();
  EXPECT_TRUE(mon.WaitFor(seconds(12), [](const auto&, int alive) { return alive == 0; }))
      << "a stopped process still counts as alive";
  const double lost_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_stop).count();
  std::printf("%s: liveliness lost %.2f s after SIGSTOP (lease 3 s)\n", std::string(transport::VendorName(vendor)).c_str(),
              lost_after_s);
  EXPECT_GE(lost_after_s, 1.0);  // not before a whole lease-worth of silence could pass
  const std::size_t before_cont = from_station(mon.Seen()).size();
  race_w->write(other_race);
  EXPECT_FALSE(race_w->wait_for_acknowledgments(std::chrono::milliseconds(500)))
      << "acknowledged by a stopped process";
  std::string console_out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, console) != nullptr) console_out += buf;  // ends with its --timeout
  const int console_rc = ::pclose(console);
  EXPECT_TRUE(WIFEXITED(console_rc) && WEXITSTATUS(console_rc) == 0) << console_out;
  const std::string pid_col = " " + std::to_string(pid) + " ";
  auto station_lines = [&](const std::string& state) {
    int n = 0;
    for (std::size_t at = 0; (at = console_out.find("station-duo-1@", at)) != std::string::npos; ++at) {
      const std::string line = console_out.substr(at, console_out.find('\n', at) - at);
      if (line.find(" station ") != std::string::npos && line.find(" " + state + " ") != std::string::npos &&
          line.find(pid_col) != std::string::npos) {
        ++n;
      }
    }
    return n;
  };
  EXPECT_GE(station_lines("starting"), 1) << console_out;
  EXPECT_GE(station_lines("silent"), 1) << console_out;

  // Running again: alive, beating.
  ::kill(station.pid(), SIGCONT);
  EXPECT_TRUE(mon.WaitFor(seconds(12), [&](const auto& v, int alive) {
    return alive >= 1 && from_station(v).size() > before_cont;
  })) << "no liveliness or heartbeat after SIGCONT";
  EXPECT_TRUE(race_w->wait_for_acknowledgments(seconds(10))) << "not acknowledged after SIGCONT";
  race_w.reset();

  // A clean stop says so before the process ends.
  const int st = station.SignalAndWait(SIGTERM, seconds(20));
  EXPECT_TRUE(st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 0) << "station status " << st;
  EXPECT_TRUE(mon.WaitFor(seconds(5), [&](const auto& v, int) {
    const auto beats = from_station(v);
    return !beats.empty() && beats.back().state == msg::kProcStopping;
  })) << "no kProcStopping heartbeat at the end";
}

TEST(E2eStatus, FastDdsHeartbeatLivelinessAndStop) { CheckHeartbeatAndLiveliness(transport::Vendor::kFastDds, 167); }

TEST(E2eStatus, CycloneDdsHeartbeatLivelinessAndStop) {
  CheckHeartbeatAndLiveliness(transport::Vendor::kCycloneDds, 168);
}

}  // namespace
}  // namespace crewsim::e2e
