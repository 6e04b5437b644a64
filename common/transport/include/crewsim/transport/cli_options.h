// Flags shared by the DDS command-line tools (crewsim topics / echo, crewsim-dds-tools).
#pragma once

#include <string>
#include <vector>

#include "crewsim/transport/participant_config.h"

namespace crewsim::transport {

struct CliOptions {
  ParticipantConfig config;   ///< --dds (default CREWSIM_DDS, else fastdds), --domain, --profile,
                              ///< --partition, --server host:port, --bind address
  long count = 10;            ///< --count: samples to print / publish
  double timeout = 10.0;      ///< --timeout: s to wait for --count samples
  double wait = 2.0;          ///< --wait: s to observe (topics) or before publishing (pub)
  double rate = 10.0;         ///< --rate: Hz to publish (pub)
  int readers = 0;            ///< --readers: matched readers to wait for before publishing (pub)
  bool quiet = false;         ///< --quiet: count samples without printing them (echo)
  bool watch = false;         ///< --watch: print the table every second (status)
  bool timeout_given = false; ///< --timeout was on the command line
};

/// Parses argv[1..] (argv[0] is the sub-command). Non-option words go to `positional`
/// (or throw when it is null). Throws crewsim::Error on a bad flag or value.
CliOptions ParseCliOptions(int argc, char** argv, std::vector<std::string>* positional);

}  // namespace crewsim::transport
