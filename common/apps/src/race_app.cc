// RaceApp: race control for every race of the session over DDS (apps.h).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "app_util.h"
#include "crewsim/apps/messages.h"
#include "crewsim/race/race_registry.h"
#include "crewsim/util/check.h"
#include "status_beacon.h"

namespace crewsim::apps {
namespace {

std::string FormatTime(double t) {
  char buf[32];
  const int m = static_cast<int>(t / 60.0);
  std::snprintf(buf, sizeof buf, "%d:%06.3f", m, t - 60.0 * m);
  return buf;
}

void PrintResults(const race::RaceStateOut& r) {
  std::printf("\nResults: race %s, %.0f m (%s)\n", r.race_id.c_str(), r.distance_m, race::RacePhaseName(r.phase));
  std::printf("%-6s %-5s %-16s %-11s %s\n", "place", "lane", "boat", "time", "margin");
  std::vector<const race::LaneStateOut*> order;
  for (const auto& l : r.lanes) {
    if (l.finished) order.push_back(&l);
  }
  std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->place < b->place; });
  for (const auto& l : r.lanes) {
    if (!l.finished) order.push_back(&l);
  }
  for (const auto* l : order) {
    if (l->finished) {
      std::printf("%-6d %-5d %-16s %-11s +%.3f s%s\n", l->place, l->lane, l->boat_id.c_str(),
                  FormatTime(l->finish_time_s).c_str(), l->margin_s, l->false_start ? "  (false start)" : "");
    } else {
      std::printf("%-6s %-5d %-16s %-11s %s(at %.2f m, last report t = %.2f s, %ld stale reports)\n", "-", l->lane,
                  l->boat_id.c_str(), l->dnf ? "DNF" : "-", l->false_start ? "(false start) " : "", l->distance,
                  l->t_last - r.t_start, l->ignored_reports);
    }
  }
  std::fflush(stdout);
}

}  // namespace

RaceApp::RaceApp(AppOptions o) : o_(std::move(o)) {}

int RaceApp::Run() {
  o_.validate();
  const race::SessionFile s = race::LoadSessionFile(o_.session_path);
  race::RaceRegistry registry;
  for (const auto& rp : s.races) registry.Add(rp);

  transport::Participant p(MakeParticipantConfig(s, o_, "race"));
  auto writer = p.create_writer<msg::RaceState>();
  struct Report {
    std::uint32_t boat;
    double t, d, v;
  };
  std::mutex mu;
  std::vector<Report> inbox;
  auto reader = p.create_reader<msg::BoatState>([&](const msg::BoatState& b) {
    std::lock_guard<std::mutex> lock(mu);
    inbox.push_back({b.boat_id, b.t, b.distance, b.speed});
  });

  // The session clock of race control: s since this process began, scaled by speed.
  const std::int64_t epoch = transport::NowNs();
  auto now_s = [&] { return o_.speed * static_cast<double>(transport::NowNs() - epoch) * 1e-9; };
  std::map<std::string, std::int64_t> t_start_ns;
  for (const auto& rp : s.races) {
    auto& rc = registry.Get(rp.id);
    rc.Arm();
    rc.StartCountdown(now_s());
    t_start_ns[rp.id] = epoch + static_cast<std::int64_t>(std::llround(rc.t_start() / o_.speed * 1e9));
    LogLine("race", "race " + rp.id + ": countdown " + std::to_string(rp.countdown_s) + " s, " +
                        std::to_string(rp.distance_m) + " m, " + std::to_string(rp.lanes.size()) + " lanes");
  }
  auto publish = [&](double now) {
    for (const auto& st : registry.States(now)) writer->write(ToMsg(st, s, t_start_ns[st.race_id]));
  };
  std::map<std::string, race::RacePhase> phase;
  std::atomic<int> n_countdown{0}, n_racing{0}, n_done{0};
  const std::size_t n_races = s.races.size();
  StatusBeacon beacon(p, "race", "race", [&] {
    return std::to_string(n_races) + " races: " + std::to_string(n_countdown.load(std::memory_order_relaxed)) +
           " in countdown, " + std::to_string(n_racing.load(std::memory_order_relaxed)) + " racing, " +
           std::to_string(n_done.load(std::memory_order_relaxed)) + " done";
  });
  beacon.SetState(msg::kProcRunning);
  std::set<std::string> finished_seen;
  std::vector<Report> batch;
  const std::int64_t period = static_cast<std::int64_t>(1e9 / (s.rates.race_state_hz * o_.speed));
  std::int64_t next_pub = transport::NowNs();
  constexpr std::int64_t kPollNs = 10'000'000;  // at most 100 wake-ups a second
  std::uint64_t unknown_reports = 0;
  std::map<std::uint32_t, std::uint64_t> reports;  // per DDS boat number
  while (!stopping()) {
    {
      std::lock_guard<std::mutex> lock(mu);
      batch.swap(inbox);
    }
    for (const auto& r : batch) {
      ++reports[r.boat];
      const std::string id = BoatIdOf(s, r.boat);
      const race::RaceParams* rp = id.empty() ? nullptr : s.RaceOf(id);
      if (rp == nullptr) {
        ++unknown_reports;
        continue;
      }
      auto& rc = registry.Get(rp->id);
      rc.OnBoatState(id, rc.t_start() + r.t, r.d, r.v);
    }
    batch.clear();
    const double now = now_s();
    registry.Tick(now);
    int counting = 0, on_course = 0, done = 0;
    for (const auto& st : registry.States(now)) {
      if (phase[st.race_id] != st.phase) {
        phase[st.race_id] = st.phase;
        LogLine("race", "race " + st.race_id + ": " + race::RacePhaseName(st.phase));
      }
      counting += st.phase == race::RacePhase::kCountdown ? 1 : 0;
      on_course += st.phase == race::RacePhase::kRacing ? 1 : 0;
      done += st.phase == race::RacePhase::kFinished || st.phase == race::RacePhase::kAborted ? 1 : 0;
      for (const auto& l : st.lanes) {
        if ((l.finished || l.dnf) && finished_seen.insert(l.boat_id).second) {
          LogLine("race", "race " + st.race_id + ": " + l.boat_id +
                              (l.finished ? " finished in " + FormatTime(l.finish_time_s) : std::string(" DNF")));
        }
      }
    }
    n_countdown.store(counting, std::memory_order_relaxed);
    n_racing.store(on_course, std::memory_order_relaxed);
    n_done.store(done, std::memory_order_relaxed);
    if (registry.AllDone()) break;
    if (transport::NowNs() >= next_pub) {
      publish(now);
      next_pub += period;
    }
    // Reports carry their own race time, so the finish times do not depend on this
    // loop's pace; it only bounds how late a phase change or the end is noticed.
    SleepUntilNs(std::min(next_pub, transport::NowNs() + kPollNs), this);
  }
  const double now = now_s();
  publish(now);
  for (const auto& st : registry.States(now)) PrintResults(st);
  std::printf("counters: race unknown_reports=%llu", static_cast<unsigned long long>(unknown_reports));
  for (const auto& [boat, n] : reports) {
    std::printf(" reports_%s=%llu", BoatIdOf(s, boat).c_str(), static_cast<unsigned long long>(n));
  }
  std::printf("\n");
  std::fflush(stdout);
  // Let the final (durable) state reach every reader: publish it again after
  // a pause (keep_last 1: a best-effort reader that missed the first gets the
  // second), then wait until every reliable reader has acknowledged it.
  SleepUntilNs(transport::NowNs() + 500'000'000);
  publish(now);
  if (!writer->wait_for_acknowledgments(std::chrono::seconds(2))) {
    LogLine("race", "warning: the final race state was not acknowledged by every reader within 2 s");
  }
  return 0;
}

}  // namespace crewsim::apps
