// crewsim: rowers on separate rigs row one simulated crew boat together.
// This main only dispatches to the subcommands.
#include <cstdio>
#include <cstring>
#include <string>

#include "cli_args.h"
#include "commands.h"
#ifdef CREWSIM_HAVE_TRANSPORT
#include "crewsim/transport/cli_commands.h"
#endif
#ifdef CREWSIM_HAVE_APPS
#include "crewsim/apps/commands.h"
#endif

namespace {

constexpr const char* kUsage =
    "usage: crewsim <command> [options]\n"
    "\n"
    "commands:\n"
    "  simulate   row one crew boat offline (synthetic rowers or recorded rig files)\n"
    "  rig-setup  counterbalance mass and spring setting for a SPRINT rig\n"
#ifdef CREWSIM_HAVE_TRANSPORT
    "  topics     list the DDS topics of a live session\n"
    "  echo       print live samples of a DDS topic\n"
#endif
#ifdef CREWSIM_HAVE_APPS
    "  launch     start every process of a session here (crewsim launch FILE [--dds V])\n"
    "  station    one rig's rower samples onto DDS (one per seat)\n"
    "  integrator one crew boat over DDS (one per crew)\n"
    "  opponents  the session's virtual opponents over DDS\n"
    "  race       race control over DDS; prints the results at the finish\n"
#endif
    "\n"
    "Run 'crewsim <command> --help' for the options of a command.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? crewsim::cli::kExitUsage : crewsim::cli::kExitOk;
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    std::puts("crewsim 0.1.0");
    return 0;
  }
  const std::string cmd = argv[1];
  if (cmd == "simulate") return crewsim::cli::RunSimulateCommand(argc - 1, argv + 1);
  if (cmd == "rig-setup") return crewsim::cli::RunRigSetupCommand(argc - 1, argv + 1);
#ifdef CREWSIM_HAVE_TRANSPORT
  if (cmd == "topics") return crewsim::transport::RunTopicsCommand(argc - 1, argv + 1);
  if (cmd == "echo") return crewsim::transport::RunEchoCommand(argc - 1, argv + 1);
#endif
#ifdef CREWSIM_HAVE_APPS
  if (cmd == "launch") return crewsim::apps::RunLaunchCommand(argc - 1, argv + 1);
  if (cmd == "station") return crewsim::apps::RunStationCommand(argc - 1, argv + 1);
  if (cmd == "integrator") return crewsim::apps::RunIntegratorCommand(argc - 1, argv + 1);
  if (cmd == "opponents") return crewsim::apps::RunOpponentsCommand(argc - 1, argv + 1);
  if (cmd == "race") return crewsim::apps::RunRaceCommand(argc - 1, argv + 1);
#endif
  std::fprintf(stderr, "crewsim: unknown command '%s'\n%s", cmd.c_str(), kUsage);
  return crewsim::cli::kExitUsage;
}
