// Cyclone DDS domains for crewsim participants: the network profile XML
// (deploy/network/cyclonedds/<profile>.xml) and a per-process registry, because
// Cyclone allows one domain instance (one configuration) per domain id per process.
#pragma once

#include <memory>
#include <string>

#include "crewsim/transport/participant_config.h"
#include "cyclone_util.h"

namespace crewsim::transport::cyclonedds {

/// The Cyclone XML configuration for `config`: the text of
/// NetworkProfilePath(config). Throws crewsim::Error for the Fast-DDS-only
/// discovery_server profile (and its discovery_server / tcp_address fields), and
/// when the file is missing or empty. CYCLONEDDS_URI is not consulted: deploy/ is
/// the one place the network configuration lives.
std::string LoadNetworkProfile(const ParticipantConfig& config);

/// One reference to a Cyclone domain instance created with dds_create_domain().
/// The domain is deleted (with every entity in it) when the last reference goes.
class DomainRef {
 public:
  virtual ~DomainRef() = default;
  virtual dds_domainid_t id() const = 0;
};

/// Creates the domain `domain_id` with `xml` or shares the one this process already
/// has. Throws crewsim::Error when the XML is rejected, or when the domain exists in
/// this process with a different XML (Cyclone cannot run two configurations of one
/// domain id in one process).
std::shared_ptr<DomainRef> AcquireDomain(int domain_id, const std::string& xml);

}  // namespace crewsim::transport::cyclonedds
