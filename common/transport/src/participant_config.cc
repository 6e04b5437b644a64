#include "crewsim/transport/participant_config.h"

#include <cstdlib>

#include "crewsim/util/check.h"

namespace crewsim::transport {

void ParticipantConfig::validate() const {
  util::RequireInRange("ParticipantConfig", "domain_id", domain_id, 0, 230);
  CREWSIM_THROW_UNLESS(network_profile == "loopback" || network_profile == "lan" ||
                           network_profile == "discovery_server" ||
                           network_profile == "discovery_server_host",
                       "ParticipantConfig.network_profile = '", network_profile,
                       "': expected loopback, lan, discovery_server or discovery_server_host");
  CREWSIM_THROW_UNLESS(discovery_server.empty() || discovery_server.find(':') != std::string::npos,
                       "ParticipantConfig.discovery_server = '", discovery_server,
                       "': expected host:port");
  CREWSIM_THROW_UNLESS(partition.find_first_of("*?[]") == std::string::npos,
                       "ParticipantConfig.partition = '", partition,
                       "': wildcards are not allowed");
}

std::string DefaultDeployDir() {
  if (const char* env = std::getenv("CREWSIM_DEPLOY_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  if (const char* src = std::getenv("CREWSIM_SOURCE_DIR"); src != nullptr && *src != '\0') {
    return std::string(src) + "/deploy";
  }
  return CREWSIM_DEFAULT_DEPLOY_DIR;
}

std::string NetworkProfilePath(const ParticipantConfig& config) {
  const std::string dir = config.deploy_dir.empty() ? DefaultDeployDir() : config.deploy_dir;
  return dir + "/network/" + std::string(VendorName(config.vendor)) + "/" +
         config.network_profile + ".xml";
}

}  // namespace crewsim::transport
