// The crewsim subcommands of a live session: station, integrator, opponents,
// race, record, gateway and launch. Each takes argv with argv[0] = the subcommand name and
// returns the exit code: 0 done, 1 failure (one line on stderr), 2 usage.
#pragma once

namespace crewsim::apps {

int RunStationCommand(int argc, char** argv);
int RunIntegratorCommand(int argc, char** argv);
int RunOpponentsCommand(int argc, char** argv);
int RunRaceCommand(int argc, char** argv);
int RunRecordCommand(int argc, char** argv);
int RunGatewayCommand(int argc, char** argv);
int RunLaunchCommand(int argc, char** argv);

}  // namespace crewsim::apps
