// IntegratorApp: one crew boat over DDS (apps.h).
#include <cstdio>
#include <mutex>
#include <vector>

#include "app_util.h"
#include "crewsim/apps/messages.h"
#include "crewsim/apps/session_clock.h"
#include "crewsim/util/check.h"

namespace crewsim::apps {

IntegratorApp::IntegratorApp(AppOptions o, std::string crew) : o_(std::move(o)), crew_(std::move(crew)) {}

int IntegratorApp::Run() {
  o_.validate();
  const race::SessionFile s = race::LoadSessionFile(o_.session_path);
  const race::SessionCrew* crew = s.FindCrew(crew_);
  CREWSIM_THROW_UNLESS(crew != nullptr, "integrator: session '", s.name, "' has no crew '", crew_, "'");
  const race::RaceParams* rp = s.RaceOf(crew_);
  CREWSIM_THROW_UNLESS(rp != nullptr, "integrator: crew '", crew_, "' is in no race");
  const std::uint32_t race = RaceNumber(s, rp->id);
  const std::uint32_t boat = BoatNumber(s, crew_);
  const std::string role = "integrator " + crew_;
  const int n_seats = static_cast<int>(crew->seats.size());

  transport::Participant p(MakeParticipantConfig(s, o_, "integrator-" + crew_));
  auto state_w = p.create_writer<msg::BoatState>();
  auto loads_w = p.create_writer<msg::SeatLoads>();
  auto stroke_w = p.create_writer<msg::StrokeMetrics>();
  std::mutex mu;
  std::vector<session::RowerSampleOut> inbox;
  auto samples_r = p.create_reader<msg::RowerSample>([&](const msg::RowerSample& m) {
    if (m.boat_id != boat) return;  // another crew's seat
    std::lock_guard<std::mutex> lock(mu);
    inbox.push_back(FromMsg(m, crew_));
  });
  RaceWatch watch(p);

  session::IntegratorOptions io;
  io.crew = crew_;
  io.output_rate_hz = s.rates.boat_state_hz;
  // Row on past the line: the race service finds the crossing between the two
  // reports that straddle it (race_control.h); a boat stopped exactly at the
  // line (the finish event lands within the root tolerance, maybe a hair short
  // of it) would never be seen to cross.
  constexpr double kRunOutM = 10.0;
  io.distance_m = rp->distance_m + kRunOutM;
  if (o_.jitter_delay_s >= 0.0) io.jitter_delay_s = o_.jitter_delay_s;
  session::IntegratorSinks sinks;
  sinks.boat_state = [&](const session::BoatStateOut& b) { state_w->write(ToMsg(b, boat)); };
  sinks.seat_loads = [&](const session::SeatLoadsOut& l) { loads_w->write(ToMsg(l, boat)); };
  sinks.stroke_metrics = [&](const session::StrokeMetricsOut& m) { stroke_w->write(ToMsg(m, boat)); };
  session::IntegratorCore core(crew->crew, io, sinks, [&](const std::string& l) { LogLine("integrator", l); });

  const std::int64_t t0 = watch.WaitForStart(race, *this);
  const SessionClock clock{t0, o_.speed};
  // Held at the start line until the start signal.
  const double held_dt = 1.0 / s.rates.boat_state_hz;
  while (t0 != 0 && !stopping() && clock.Now() < 0.0) {
    state_w->write(HeldBoatState(clock.Now(), boat, n_seats));
    SleepUntilNs(transport::NowNs() + static_cast<std::int64_t>(held_dt / o_.speed * 1e9), this);
  }
  if (t0 != 0) LogLine(role, "racing: " + std::to_string(n_seats) + " seats, " + std::to_string(rp->distance_m) + " m");
  std::vector<session::RowerSampleOut> batch;
  bool running = t0 != 0;
  bool reported = false;
  std::uint64_t after_finish = 0;
  const std::int64_t tick_ns = static_cast<std::int64_t>(1e6 / o_.speed);  // 1 ms of wall time per session ms
  while (!stopping()) {
    {
      std::lock_guard<std::mutex> lock(mu);
      batch.swap(inbox);
    }
    if (running) {
      for (const auto& smp : batch) core.OnRowerSample(smp);
    } else {
      after_finish += batch.size();  // the boat is home: nothing to integrate
    }
    batch.clear();
    if (running) {
      running = core.Tick(clock.Now());
      if (!running && !reported) {
        reported = true;
        LogLine(role, "run-out done (" + std::to_string(kRunOutM) + " m past the line) at t = " +
                          std::to_string(core.last_state().t) + " s");
      }
    }
    SleepUntilNs(transport::NowNs() + (running ? tick_ns : 20'000'000), this);
  }
  const auto& c = core.counters();
  std::printf(
      "counters: integrator %s accepted=%llu rejected_duplicate_station=%llu rejected_invalid=%llu "
      "invalid_non_finite=%llu invalid_time=%llu invalid_range=%llu late_dropped=%llu seat_takeovers=%llu "
      "seat_absences=%llu seat_returns=%llu seats_present=%d after_finish=%llu\n",
      crew_.c_str(), static_cast<unsigned long long>(c.accepted),
      static_cast<unsigned long long>(c.rejected_duplicate_station),
      static_cast<unsigned long long>(c.rejected_invalid),
      static_cast<unsigned long long>(c.invalid[session::SampleFault::kNonFinite]),
      static_cast<unsigned long long>(c.invalid[session::SampleFault::kTimeNotIncreasing]),
      static_cast<unsigned long long>(c.invalid[session::SampleFault::kOutOfRange]),
      static_cast<unsigned long long>(c.late_dropped), static_cast<unsigned long long>(c.seat_takeovers),
      static_cast<unsigned long long>(c.seat_absences), static_cast<unsigned long long>(c.seat_returns),
      c.seats_present, static_cast<unsigned long long>(after_finish));
  std::fflush(stdout);
  return 0;
}

}  // namespace crewsim::apps
