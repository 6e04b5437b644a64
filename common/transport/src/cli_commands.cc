#include "crewsim/transport/cli_commands.h"

#include <cstdio>

namespace crewsim::transport {

int RunTopicsCommand(int, char**) {
  std::fprintf(stderr, "crewsim topics: not implemented yet\n");
  return 2;
}

int RunEchoCommand(int, char**) {
  std::fprintf(stderr, "crewsim echo: not implemented yet\n");
  return 2;
}

}  // namespace crewsim::transport
