// Registers the Cyclone DDS backend. This file is an INTERFACE source of
// crewsim::transport_cyclonedds, compiled into every program that links it, so
// linking the target is enough to make Vendor::kCycloneDds available.
#include <memory>

#include "crewsim/transport/backend.h"

namespace crewsim::transport::cyclonedds {
std::unique_ptr<ParticipantBackend> CreateParticipant(const ParticipantConfig& config);
}  // namespace crewsim::transport::cyclonedds

namespace {
[[maybe_unused]] const bool kCycloneRegistered = crewsim::transport::RegisterBackend(
    crewsim::transport::Vendor::kCycloneDds, &crewsim::transport::cyclonedds::CreateParticipant);
}  // namespace
