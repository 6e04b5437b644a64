// crewsim simulate: one crew boat, offline.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "crewsim/sim/crew_builder.h"
#include "crewsim/sim/simulate.h"
#include "crewsim/util/check.h"

namespace crewsim::cli {
namespace {

constexpr const char* kHelp =
    "usage: crewsim simulate [options]\n"
    "\n"
    "Rows one crew boat over a distance with the SPRINT boat model (hull,\n"
    "oars, 5-body rowers) and closed-loop synthetic rowers or recorded rig\n"
    "files, then prints the result.\n"
    "\n"
    "options:\n"
    "  --boat CLASS        1x 2x 4x 2- 4- 4+ 8+ (default 1x; taken from --crew if given)\n"
    "  --crew FILE         crew file (YAML): seats bow first, body, source per seat\n"
    "  --rate SPM          stroke rate of synthetic rowers (default 32)\n"
    "  --power W           mean handle power per rower over a stroke cycle, as an\n"
    "                      ergometer shows it (default 350)\n"
    "  --peak-force N      fixed peak handle force per oar instead of --power\n"
    "  --ratio R           target drive/cycle time ratio instead of --power\n"
    "  --variability V     stroke-to-stroke variability (relative std, default 0.02)\n"
    "  --distance M        race distance (default 2000)\n"
    "  --duration S        stop after S seconds (with --distance 0: a timed piece)\n"
    "  --out FILE.csv      time series (header + one row per sample)\n"
    "  --csv-rate HZ       CSV sample rate (default 1000)\n"
    "  --summary FILE.json summary with per-seat stroke metrics and lambda\n"
    "  --rtol X            integrator relative tolerance (default 1e-4)\n"
    "  --atol-scale K      multiply every absolute tolerance by K (default 1)\n"
    "  --quiet             print nothing but errors\n"
    "  --help              this text\n"
    "\n"
    "exit codes: 0 success, 1 simulation or file error, 2 bad command line\n";

std::string Clock(double s) {
  if (!std::isfinite(s)) return "-:--.-";
  const long tenths = std::lround(s * 10.0);  // round once, so 59.96 s shows as 1:00.0
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%ld:%02ld.%ld", tenths / 600, (tenths / 10) % 60, tenths % 10);
  return buf;
}

}  // namespace

int RunSimulateCommand(int argc, char** argv) {
  try {
    const Args args(argc, argv, 1,
                    {{"boat"}, {"crew"}, {"rate"}, {"power"}, {"peak-force"}, {"ratio"}, {"variability"},
                     {"distance"}, {"duration"}, {"out"}, {"csv-rate"}, {"summary"}, {"rtol"}, {"atol-scale"},
                     {"quiet", false}, {"help", false}});
    if (args.Has("help")) {
      std::fputs(kHelp, stdout);
      return kExitOk;
    }
    if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
    sim::SimulateRequest req;
    try {
      if (const auto crew = args.String("crew")) {
        req.crew = config::LoadCrewConfig(*crew);
        if (const auto boat = args.String("boat")) {
          if (physics::ParseBoatClass(*boat) != req.crew.boat) {
            throw UsageError("--boat " + *boat + " contradicts the crew file's boat " +
                             std::string(physics::BoatClassName(req.crew.boat)));
          }
        }
      } else {
        req.crew = config::DefaultCrew(physics::ParseBoatClass(args.String("boat").value_or("1x")));
      }
    } catch (const Error& e) {
      if (!args.Has("crew")) throw UsageError(e.what());
      throw;
    }
    req.flags.rate_spm = args.Number("rate");
    req.flags.power_W = args.Number("power");
    req.flags.peak_force_N = args.Number("peak-force");
    req.flags.drive_ratio = args.Number("ratio");
    req.flags.variability = args.Number("variability");
    const int modes = req.flags.power_W.has_value() + req.flags.peak_force_N.has_value() +
                      req.flags.drive_ratio.has_value();
    if (modes > 1) throw UsageError("give at most one of --power, --peak-force, --ratio");
    if (req.flags.peak_force_N || req.flags.drive_ratio) {
      req.flags.power_W = 0.0;  // the other modes replace the power controller
    } else if (!req.crew.defaults.power_W) {
      bool any_seat_power = false;
      for (const auto& s : req.crew.seats) any_seat_power |= s.synthetic.power_W.has_value();
      if (!req.flags.power_W && !any_seat_power) req.flags.power_W = 350.0;
    }
    req.distance_m = args.Number("distance").value_or(2000.0);
    req.duration_s = args.Number("duration").value_or(0.0);
    req.csv_path = args.String("out").value_or("");
    req.csv_rate_hz = args.Number("csv-rate").value_or(1000.0);
    req.summary_path = args.String("summary").value_or("");
    req.rtol = args.Number("rtol").value_or(1e-4);
    req.atol_scale = args.Number("atol-scale").value_or(1.0);
    try {
      req.validate();
      for (int i = 0; i < static_cast<int>(req.crew.seats.size()); ++i) {
        if (req.crew.seats[static_cast<std::size_t>(i)].source == config::SeatSourceKind::kSynthetic) {
          sim::SeatSyntheticParams(req.crew, i, req.flags);  // validates the merged settings
        }
      }
    } catch (const Error& e) {
      throw UsageError(e.what());
    }

    const bool quiet = args.Has("quiet");
    const bool tty = !quiet && isatty(STDERR_FILENO);
    auto last = std::chrono::steady_clock::now();
    const double goal = req.distance_m;
    sim::ProgressFn progress;
    if (tty) {
      progress = [&](double t, double d, double v) {
        const auto now = std::chrono::steady_clock::now();
        if (v != 0.0 && now - last < std::chrono::milliseconds(100)) return;
        last = now;
        const int width = 30;
        const int done = goal > 0 ? static_cast<int>(width * std::min(1.0, d / goal)) : 0;
        std::fprintf(stderr, "\r[%s%s] %6.0f / %.0f m  %s  %4.2f m/s", std::string(done, '#').c_str(),
                     std::string(width - done, ' ').c_str(), d, goal, Clock(t).c_str(), v);
        if (v == 0.0) std::fputc('\n', stderr);
      };
    }
    const sim::RaceSummary r = sim::RunSimulate(req, progress);
    if (!quiet) {
      std::printf("%s %s %.0f m in %s (%s /500 m, %.2f m/s)%s\n", r.boat.c_str(),
                  r.finished ? "rowed" : "reached", r.distance_m, Clock(r.elapsed_s).c_str(),
                  Clock(r.split_500m_s).c_str(), r.mean_speed_mps, r.finished ? "" : " [not finished]");
      std::printf("%-5s %-12s %6s %6s %7s %7s %8s %8s %9s\n", "seat", "name", "spm", "ratio", "power",
                  "peak F", "catch", "finish", "lambda F");
      for (const auto& s : r.seats) {
        std::printf("%-5d %-12.12s %6.1f %6.2f %6.0fW %6.0fN %7.1f° %7.1f° %9.3f\n", s.seat, s.name.c_str(),
                    s.metrics.rate_spm.mean, s.metrics.drive_ratio.mean, s.metrics.mean_power.mean,
                    s.metrics.peak_force.mean, s.metrics.catch_angle_deg.mean, s.metrics.finish_angle_deg.mean,
                    s.lambda_force);
      }
      if (!req.csv_path.empty()) std::printf("time series: %s\n", req.csv_path.c_str());
      if (!req.summary_path.empty()) std::printf("summary: %s\n", req.summary_path.c_str());
    }
    return kExitOk;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "crewsim simulate: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crewsim simulate: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace crewsim::cli
