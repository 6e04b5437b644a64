// The crewsim subcommands station, integrator, opponents, race, launch (commands.h).
#include "crewsim/apps/commands.h"

#include <cerrno>
#include <cmath>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "crewsim/apps/apps.h"
#include "crewsim/race/opponents.h"
#include "crewsim/transport/erased.h"
#include "crewsim/transport/recorder.h"
#include "crewsim/util/check.h"

namespace crewsim::apps {
namespace {

struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Parsed {
  std::map<std::string, std::string> flags;
  std::vector<std::string> positional;
  bool help = false;
};

Parsed Parse(int argc, char** argv, const std::set<std::string>& known) {
  Parsed p;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      p.help = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      p.positional.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    } else {
      if (i + 1 >= argc) throw Usage("--" + name + " needs a value");
      value = argv[++i];
    }
    if (!known.count(name)) throw Usage("unknown flag --" + name);
    p.flags[name] = value;
  }
  return p;
}

double Number(const Parsed& p, const std::string& name, double fallback) {
  auto it = p.flags.find(name);
  if (it == p.flags.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0') throw Usage("--" + name + ": not a number: '" + it->second + "'");
  return v;
}

std::string Str(const Parsed& p, const std::string& name, const std::string& fallback = {}) {
  auto it = p.flags.find(name);
  return it == p.flags.end() ? fallback : it->second;
}

AppOptions Common(const Parsed& p) {
  AppOptions o;
  o.session_path = Str(p, "session");
  if (o.session_path.empty() && !p.positional.empty()) o.session_path = p.positional[0];
  if (o.session_path.empty()) throw Usage("--session FILE is required");
  if (p.flags.count("dds")) {
    try {
      o.vendor = transport::ParseVendor(Str(p, "dds"));
    } catch (const std::exception& e) {
      throw Usage(std::string("--dds: ") + e.what());
    }
  }
  o.domain = static_cast<int>(Number(p, "domain", -1));
  o.speed = Number(p, "speed", 1.0);
  const double rt = Number(p, "realtime", 0.0);
  if (rt != std::floor(rt) || rt < 0.0 || rt > 99.0) {
    throw Usage("--realtime: '" + Str(p, "realtime") + "': a SCHED_FIFO priority 1..99 (0: off)");
  }
  o.realtime_priority = static_cast<int>(rt);
  return o;
}

const std::set<std::string> kCommonFlags{"session", "dds", "domain", "speed", "realtime"};
std::set<std::string> With(std::initializer_list<std::string> extra) {
  std::set<std::string> s = kCommonFlags;
  s.insert(extra);
  return s;
}

std::atomic<App*> g_app{nullptr};
extern "C" void OnSignal(int) {
  if (App* a = g_app.load()) a->Stop();
}

int RunApp(App& app, const char* cmd, const AppOptions& o) {
  if (o.realtime_priority > 0) {
    std::string why;
    if (!SetRealtimePriority(o.realtime_priority, &why)) {
      std::fprintf(stderr, "crewsim %s: warning: --realtime %d: SCHED_FIFO refused (%s): running at normal priority\n",
                   cmd, o.realtime_priority, why.c_str());
    }
  }
  g_app.store(&app);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const int rc = app.Run();
  g_app.store(nullptr);
  return rc;
}

/// Runs `body`, mapping usage errors to 2 and every other error to 1 (one line on stderr).
template <class F>
int Guard(const char* cmd, const char* usage, int argc, char** argv, const std::set<std::string>& flags, F body) {
  try {
    Parsed p = Parse(argc, argv, flags);
    if (p.help) {
      std::fputs(usage, stdout);
      return 0;
    }
    return body(p);
  } catch (const Usage& e) {
    std::fprintf(stderr, "crewsim %s: %s\n%s", cmd, e.what(), usage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crewsim %s: %s\n", cmd, e.what());
    return 1;
  }
}

// "a,b,c" -> {"a", "b", "c"}; a usage error naming `flag` on an empty item.
std::vector<std::string> SplitList(const std::string& flag, const std::string& list) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = list.find(',', from);
    const std::string item = list.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    if (item.empty()) throw Usage("--" + flag + " '" + list + "': empty item");
    out.push_back(item);
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

// A usage error unless `address` is HOST:PORT (ParseHostPort).
void CheckHttpAddress(const std::string& address) {
  std::string host;
  int port = 0;
  try {
    ParseHostPort(address, &host, &port);
  } catch (const std::exception& e) {
    throw Usage(e.what());
  }
}

constexpr const char* kCommonHelp =
    "  --session FILE  the session file (deploy/sessions/*.yaml)\n"
    "  --dds V         fastdds | cyclonedds (overrides the file's dds.vendor)\n"
    "  --domain N      DDS domain id (overrides dds.domain)\n"
    "  --speed X       session seconds per wall second, 0.1..20 (default 1)\n"
    "  --realtime P    run under SCHED_FIFO priority P, 1..99 (needs CAP_SYS_NICE or an\n"
    "                  rtprio limit; refused: a warning, normal priority)\n";

}  // namespace

int RunStationCommand(int argc, char** argv) {
  static const std::string usage = std::string(
                                       "usage: crewsim station --session FILE --crew ID --seat N [options]\n"
                                       "  publishes one seat's rower samples (synthetic rower or rig file)\n") +
                                   kCommonHelp +
                                   "  --silent-at T --silent-for D  test fault: publish nothing for D s from race time T\n"
                                   "  --garbage-at T  test fault: publish NaN, out-of-range, backwards samples at T\n"
                                   "  --crash-at T    test fault: die of SIGKILL at race time T (no goodbye, no DDS\n"
                                   "                  clean-up), as a rig PC losing power; a station started\n"
                                   "                  after T (its restart) does not\n"
                                   "  --write-log FILE  at the end, one CSV line per published sample:\n"
                                   "                  seq,t_s,t_source_ns (when each sample left this station)\n";
  return Guard("station", usage.c_str(), argc, argv,
               With({"crew", "seat", "silent-at", "silent-for", "garbage-at", "crash-at", "write-log"}),
               [&](const Parsed& p) {
                 AppOptions o = Common(p);
                 if (Str(p, "crew").empty()) throw Usage("--crew ID is required");
                 if (!p.flags.count("seat")) throw Usage("--seat N is required");
                 StationFaults f;
                 f.silent_at = Number(p, "silent-at", -1.0);
                 f.silent_for = Number(p, "silent-for", 0.0);
                 f.garbage_at = Number(p, "garbage-at", -1.0);
                 f.crash_at = Number(p, "crash-at", -1.0);
                 StationApp app(o, Str(p, "crew"), static_cast<int>(Number(p, "seat", 1)), f, Str(p, "write-log"));
                 return RunApp(app, "station", o);
               });
}

int RunIntegratorCommand(int argc, char** argv) {
  static const std::string usage =
      std::string("usage: crewsim integrator --session FILE --crew ID[,ID...]|all [options]\n"
                  "  integrates crew boats from their stations' samples: one crew, several\n"
                  "  (comma-separated) or every crew of the session (all), in one process\n") +
      kCommonHelp +
      "  --jitter-delay S  longest wait for a late seat, s (default 0.03)\n"
      "  --checkpoint-dir DIR  write each crew's hull there 4 times a second and, started again\n"
      "                  after a crash, resume the boats from it (crewsim launch sets it)\n"
      "  --crash-at T    test fault: die of SIGKILL at race time T if integrating before T\n";
  return Guard("integrator", usage.c_str(), argc, argv, With({"crew", "jitter-delay", "checkpoint-dir", "crash-at"}),
               [&](const Parsed& p) {
    AppOptions o = Common(p);
    o.jitter_delay_s = Number(p, "jitter-delay", -1.0);
    const std::string list = Str(p, "crew");
    if (list.empty()) throw Usage("--crew ID is required");
    const std::vector<std::string> crews = SplitList("crew", list);
    if (crews.size() > 1) {
      for (const auto& c : crews) {
        if (c == "all") throw Usage("--crew: 'all' stands alone");
      }
    }
    IntegratorApp app(o, crews, Str(p, "checkpoint-dir"), Number(p, "crash-at", -1.0));
    return RunApp(app, "integrator", o);
  });
}

int RunOpponentsCommand(int argc, char** argv) {
  static const std::string usage = std::string(
                                       "usage: crewsim opponents --session FILE [--id ID] [options]\n"
                                       "  rows the session's virtual opponents (all, or --id)\n") +
                                   kCommonHelp;
  return Guard("opponents", usage.c_str(), argc, argv, With({"id"}), [&](const Parsed& p) {
    const AppOptions o = Common(p);
    OpponentsApp app(o, Str(p, "id"));
    return RunApp(app, "opponents", o);
  });
}

int RunRaceCommand(int argc, char** argv) {
  static const std::string usage = std::string(
                                       "usage: crewsim race --session FILE [options]\n"
                                       "  race control for every race of the session; prints the results\n") +
                                   kCommonHelp;
  return Guard("race", usage.c_str(), argc, argv, kCommonFlags, [&](const Parsed& p) {
    const AppOptions o = Common(p);
    RaceApp app(o);
    return RunApp(app, "race", o);
  });
}

int RunRecordCommand(int argc, char** argv) {
  static const std::string usage =
      std::string("usage: crewsim record --session FILE --out DIR [options]\n"
                  "  records the session's topics: DIR/<topic>.csv (one line per sample, every\n"
                  "  field of its IDL type) and DIR/manifest.yaml (samples, writers, losses);\n"
                  "  stops on Ctrl-C or after --duration\n") +
      kCommonHelp +
      "  --out DIR       the recording directory (created; must not hold a recording)\n"
      "  --topics LIST   comma-separated topic names (default: every topic but boat_feedback)\n"
      "  --duration S    stop after S seconds (default: until Ctrl-C)\n"
      "  --progress S    print what was recorded every S seconds (default 10)\n";
  return Guard("record", usage.c_str(), argc, argv, With({"out", "topics", "duration", "progress"}),
               [&](const Parsed& p) {
                 const AppOptions o = Common(p);
                 const std::string dir = Str(p, "out");
                 if (dir.empty()) throw Usage("--out DIR is required");
                 std::vector<std::string> topics;
                 if (p.flags.count("topics")) topics = SplitList("topics", Str(p, "topics"));
                 for (const auto& t : topics) {
                   try {
                     (void)transport::TypeIdForTopic(t);
                   } catch (const std::exception& e) {
                     throw Usage(std::string("--topics: ") + e.what());
                   }
                 }
                 RecordApp app(o, dir, topics, Number(p, "duration", 0.0), Number(p, "progress", 10.0));
                 return RunApp(app, "record", o);
               });
}

int RunGatewayCommand(int argc, char** argv) {
  static const std::string usage =
      std::string("usage: crewsim gateway --session FILE [--http HOST:PORT] [options]\n"
                  "  the coach console: a web page (open http://HOST:PORT/ in a browser) with the\n"
                  "  course, every boat, each seat's last stroke and the processes, live;\n"
                  "  /state.json for scripts, /events (Server-Sent Events) for the page\n") +
      kCommonHelp +
      "  --http HOST:PORT  where to serve (default 127.0.0.1:8080; 0.0.0.0:PORT for a club's\n"
      "                  LAN: no TLS, no login; port 0: any free port, printed)\n"
      "  --rate HZ       snapshots pushed to the pages per second, 0.5..50 (default 5)\n";
  return Guard("gateway", usage.c_str(), argc, argv, With({"http", "rate"}), [&](const Parsed& p) {
    const AppOptions o = Common(p);
    const std::string http = Str(p, "http", "127.0.0.1:8080");
    CheckHttpAddress(http);
    GatewayApp app(o, http, Number(p, "rate", 5.0));
    return RunApp(app, "gateway", o);
  });
}

int RunLaunchCommand(int argc, char** argv) {
  static const std::string usage =
      std::string("usage: crewsim launch FILE [--dds fastdds|cyclonedds] [--domain N] [--speed X]\n"
                  "                      [--jitter-delay S] [--realtime P] [--record DIR]\n"
                  "                      [--gateway HOST:PORT]\n"
                  "  starts every process of a session here, shows their status, stops them all\n"
                  "  on Ctrl-C or when the race ends\n") +
      kCommonHelp +
      "  --jitter-delay S  the integrators' longest wait for a late seat, s (default 0.03)\n"
      "  --record DIR    also run a recorder (crewsim record) that writes the session into DIR\n"
      "  --gateway HOST:PORT  also run the coach console (crewsim gateway) there\n";
  return Guard("launch", usage.c_str(), argc, argv, With({"jitter-delay", "record", "gateway"}), [&](const Parsed& p) {
    LaunchOptions lo;
    lo.app = Common(p);
    lo.app.jitter_delay_s = Number(p, "jitter-delay", -1.0);
    lo.app.validate();
    const race::SessionFile s = race::LoadSessionFile(lo.app.session_path);
    lo.app.session_path = s.path;
    if (p.flags.count("record")) {
      if (Str(p, "record").empty()) throw Usage("--record DIR: empty directory name");
      lo.record_dir = std::filesystem::absolute(Str(p, "record")).string();
      transport::Recorder::CheckDirectory(lo.record_dir);  // before any process starts
    }
    if (p.flags.count("gateway")) {
      lo.gateway_address = Str(p, "gateway");
      CheckHttpAddress(lo.gateway_address);
    }
    // A ghost's recording is read when the opponents process builds it; a bad one is
    // reported here, before ten processes start (and the opponents' restarts retry it).
    for (const auto& op : s.opponents) {
      if (op.kind == race::OpponentKind::kGhost) {
        (void)race::LoadGhostCsv(op.ghost_file, static_cast<std::uint32_t>(op.ghost_boat_id));
      }
    }
    char exe[4096];
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    CREWSIM_THROW_UNLESS(n > 0, "launch: cannot find the crewsim executable (/proc/self/exe)");
    exe[n] = '\0';
    lo.exe = exe;
    // The integrators' checkpoints live as long as this launch (an integrator that dies
    // is started again and resumes from them).
    std::string state_tmpl = (std::filesystem::temp_directory_path() / "crewsim-launch-XXXXXX").string();
    CREWSIM_THROW_UNLESS(::mkdtemp(state_tmpl.data()) != nullptr, "launch: cannot create a state directory in ",
                         std::filesystem::temp_directory_path().string(), ": ", std::strerror(errno));
    lo.state_dir = state_tmpl;
    const std::shared_ptr<void> state_cleanup(nullptr, [dir = lo.state_dir](void*) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    });
    const auto specs = BuildLaunchSpecs(s, lo);
    std::printf("crewsim launch: session '%s', %zu processes, dds %s, domain %d, speed %g\n", s.name.c_str(),
                specs.size(), lo.app.vendor ? std::string(transport::VendorName(*lo.app.vendor)).c_str()
                                            : race::DdsVendorName(s.vendor),
                lo.app.domain >= 0 ? lo.app.domain : s.domain, lo.app.speed);
    std::fflush(stdout);
    race::LauncherOptions opt;
    std::map<std::string, race::ProcState> seen;
    opt.on_status = [&](const std::vector<race::ProcessStatus>& all) {
      for (const auto& st : all) {
        auto it = seen.find(st.name);
        if (it != seen.end() && it->second == st.state) continue;
        seen[st.name] = st.state;
        std::printf("launch | %s\n", race::FormatStatus(st).c_str());
      }
      std::fflush(stdout);
    };
    race::Launcher launcher(opt);
    race::Launcher::InstallSignalHandlers(&launcher);
    launcher.Start(specs);
    const int rc = launcher.Run();
    race::Launcher::InstallSignalHandlers(nullptr);
    std::printf("crewsim launch: all processes stopped, exit %d\n", rc);
    return rc;
  });
}

}  // namespace crewsim::apps
