// Listed as an INTERFACE source of crewsim::transport_fastdds: compiled into every
// program that links the backend, so the static initialiser below always runs.
#include "crewsim/transport/backend.h"

namespace crewsim::transport::fastdds {
std::unique_ptr<ParticipantBackend> CreateParticipant(const ParticipantConfig& config);
}  // namespace crewsim::transport::fastdds

namespace {
const bool kFastDdsRegistered = crewsim::transport::RegisterBackend(
    crewsim::transport::Vendor::kFastDds, &crewsim::transport::fastdds::CreateParticipant);
}  // namespace
