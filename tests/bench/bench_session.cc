// Session benchmarks (issue 4):
//
//  latency   an 8+ session (8 station processes, the integrator, the race
//            service: `crewsim <role>` children, as `crewsim launch` starts
//            them) per vendor at a station rate of 100 Hz and 1 kHz; this
//            process is the display subscriber. For every boat state at
//            session time T it measures, on arrival (CLOCK_REALTIME, one host):
//              sample->state = arrival - write time of the stations' sample at T
//                              (the newest sample write of that instant over the seats)
//              pipeline      = arrival - the wall time the integrator may compute T
//                              (t_start + T + jitter_delay): integration, publication,
//                              transport, without the jitter buffer the design holds.
//  capacity  how many 8+ crews (IntegratorCore fed by 8 StationCores each,
//            in one process, no DDS) plus opponents (pace boats and model 8+
//            crews) one process advances in real time: the wall time per
//            simulated second.
//
//   bench_session [--latency] [--capacity] [--seconds S]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "crewsim/apps/apps.h"
#include "crewsim/msg/boat_state.h"
#include "crewsim/msg/rower_sample.h"
#include "crewsim/race/launcher.h"
#include "crewsim/race/opponents.h"
#include "crewsim/session/integrator_core.h"
#include "crewsim/session/station_core.h"
#include "crewsim/sim/crew_builder.h"
#include "crewsim/transport/participant.h"

#ifndef CREWSIM_EXE
#error "CREWSIM_EXE must name the crewsim executable"
#endif

using namespace crewsim;

namespace {

double Pct(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

void Latency(transport::Vendor vendor, double rate, int domain, double seconds) {
  const double jitter = rate >= 500 ? 0.01 : 0.03;
  const auto dir = std::filesystem::temp_directory_path() / ("crewsim_bench_" + std::to_string(domain));
  std::filesystem::create_directories(dir);
  const auto path = dir / "session.yaml";
  {
    std::ofstream f(path);
    f << "session: bench-8\ndds: {vendor: fastdds, domain: " << domain << ", network: loopback}\n"
      << "rates: {seat_sample_hz: " << rate << ", boat_state_hz: 100, race_state_hz: 10}\n"
      << "crews:\n  - id: eight\n    boat: 8+\n    seats:\n";
    for (int i = 0; i < 8; ++i) f << "      - {name: R" << i + 1 << ", height_m: 1.88, mass_kg: 86}\n";
    f << "races:\n  - {id: r, distance_m: 2000, countdown_s: 3, lanes: [eight], max_duration_s: " << seconds << "}\n";
  }
  const race::SessionFile s = race::LoadSessionFile(path.string());
  transport::ParticipantConfig pc;
  pc.vendor = vendor;
  pc.domain_id = domain;
  transport::Participant p(pc);
  std::mutex mu;
  std::map<long long, std::int64_t> sample_write;  // slot -> latest write time over seats
  std::vector<std::pair<double, std::int64_t>> states;  // (T, arrival)
  auto rs = p.create_reader<msg::RowerSample>([&](const msg::RowerSample& m) {
    std::lock_guard<std::mutex> l(mu);
    auto& w = sample_write[std::llround(m.t * rate)];
    w = std::max(w, m.header.t_source_ns);
  });
  auto bs = p.create_reader<msg::BoatState>([&](const msg::BoatState& m) {
    const std::int64_t now = transport::NowNs();
    if (m.t <= 1.0) return;  // held states and the first second (discovery, warm-up)
    std::lock_guard<std::mutex> l(mu);
    states.emplace_back(m.t, now);
  });
  std::int64_t t_start_ns = 0;
  auto race_r = p.create_reader<msg::RaceState>([&](const msg::RaceState& m) {
    std::lock_guard<std::mutex> l(mu);
    if (m.t_start_ns != 0) t_start_ns = m.t_start_ns;
  });
  apps::LaunchOptions lo;
  lo.app.session_path = path.string();
  lo.app.vendor = vendor;
  lo.app.jitter_delay_s = jitter;
  lo.exe = CREWSIM_EXE;
  auto specs = apps::BuildLaunchSpecs(s, lo);
  race::LauncherOptions opt;
  opt.on_line = [](const std::string&, bool, const std::string&) {};
  race::Launcher launcher(opt);
  launcher.Start(specs);
  launcher.Run();  // the race ends at max_duration_s (DNF): the race service exits, the rest stop
  std::vector<double> s2s, pipe;
  {
    std::lock_guard<std::mutex> l(mu);
    for (const auto& [T, arrival] : states) {
      auto it = sample_write.find(std::llround(T * rate));
      if (it != sample_write.end()) s2s.push_back(static_cast<double>(arrival - it->second) * 1e-6);
      if (t_start_ns != 0) {
        const double ready = static_cast<double>(t_start_ns) + (T + jitter) * 1e9;
        pipe.push_back((static_cast<double>(arrival) - ready) * 1e-6);
      }
    }
  }
  std::printf("latency %-10s 8+ stations %5.0f Hz, boat state 100 Hz, jitter %2.0f ms: %zu states; "
              "sample->state p50 %.2f ms p99 %.2f ms; pipeline p50 %.3f ms p99 %.3f ms max %.3f ms; "
              "rower samples lost %llu\n",
              std::string(transport::VendorName(vendor)).c_str(), rate, jitter * 1e3, pipe.size(), Pct(s2s, 0.5),
              Pct(s2s, 0.99), Pct(pipe, 0.5), Pct(pipe, 0.99), Pct(pipe, 1.0),
              static_cast<unsigned long long>(rs->status().lost));
  std::fflush(stdout);
  std::filesystem::remove_all(dir);
}

// N 8+ crews (8 synthetic StationCores each -> IntegratorCore, 100 Hz) and M
// opponents for `seconds` of session time as fast as possible; returns wall
// seconds per session second.
double Capacity(int crews, int pace, int models, double seconds) {
  struct Crew {
    std::vector<std::unique_ptr<session::StationCore>> st;
    std::unique_ptr<session::IntegratorCore> in;
  };
  std::vector<Crew> all(static_cast<std::size_t>(crews));
  const config::CrewConfig cfg = config::DefaultCrew(physics::BoatClass::k8plus);
  const sim::CrewInputs inputs = sim::BuildCrewInputs(cfg, {});
  for (auto& c : all) {
    session::IntegratorOptions io;
    io.distance_m = 0.0;
    io.max_time_s = 36000.0;
    io.output_rate_hz = 100.0;
    c.in = std::make_unique<session::IntegratorCore>(cfg, io, session::IntegratorSinks{}, [](const std::string&) {});
    for (int i = 0; i < 8; ++i) {
      auto src = std::make_unique<session::SyntheticStationSource>(sim::SeatSyntheticParams(cfg, i, {}),
                                                                   sim::SeatSyntheticRig(*inputs.model, i));
      session::StationOptions so;
      so.seat = i + 1;
      so.station_id = static_cast<std::uint64_t>(i + 1);
      c.st.push_back(std::make_unique<session::StationCore>(std::move(src), so, physics::MakePdd(physics::PddFlywheel::kConcept2, 5),
                                                            physics::HandForceEstimatorConfig{}, [](const std::string&) {}));
    }
  }
  std::vector<std::unique_ptr<race::Opponent>> ops;
  for (int i = 0; i < pace; ++i) ops.push_back(std::make_unique<race::PaceBoat>("p", race::PaceBoatParams{}));
  for (int i = 0; i < models; ++i) {
    race::ModelCrewParams mp;
    mp.crew = cfg;
    mp.race_distance_m = 2000.0;
    ops.push_back(std::make_unique<race::ModelCrew>("m", mp));
  }
  const auto w0 = std::chrono::steady_clock::now();
  for (double now = 0.01; now <= seconds + 1e-9; now += 0.01) {
    for (auto& c : all) {
      for (auto& st : c.st) st->Poll(now, [&](const session::RowerSampleOut& o) { c.in->OnRowerSample(o); });
      c.in->Tick(now);
      for (auto& st : c.st) st->SetBoatSpeed(c.in->last_state().speed);
    }
    for (auto& o : ops) o->StateAt(now);
  }
  const double f = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count() / seconds;
  if (!all.empty()) std::printf("  (crew 1 rowed %.1f m in %.0f s)\n", all[0].in->last_state().distance, seconds);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  bool lat = false, cap = false;
  double seconds = 20.0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--latency")) lat = true;
    else if (!std::strcmp(argv[i], "--capacity")) cap = true;
    else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = std::atof(argv[++i]);
  }
  if (!lat && !cap) lat = cap = true;
  if (lat) {
    int domain = 224;
    for (auto v : transport::AvailableVendors()) {
      for (double rate : {100.0, 1000.0}) Latency(v, rate, domain++, seconds);
    }
  }
  if (cap) {
    for (int n : {1, 2, 4, 8, 16}) {
      const double f = Capacity(n, 0, 0, 5.0);
      std::printf("capacity: %2d 8+ crews (8 stations + integrator each, 100 Hz), 0 opponents: %.3f wall s per session s%s\n",
                  n, f, f <= 1.0 ? " (real time)" : " (NOT real time)");
      std::fflush(stdout);
    }
    {
      const double f = Capacity(16, 32, 32, 5.0);
      std::printf("capacity: 16 8+ crews + 32 pace boats + 32 model 8+ crews in one process: %.3f wall s per session s%s\n",
                  f, f <= 1.0 ? " (real time)" : " (NOT real time)");
    }
    for (auto [pace, models] : {std::pair{64, 0}, std::pair{0, 1}, std::pair{0, 4}}) {
      const double f = Capacity(0, pace, models, 5.0);
      std::printf("capacity: %d pace boats + %d model 8+ crews: %.4f wall s per session s\n", pace, models, f);
      std::fflush(stdout);
    }
  }
  return 0;
}
