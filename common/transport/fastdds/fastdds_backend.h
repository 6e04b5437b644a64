// Fast DDS 2.9 backend (C++ DDS API). Internal to crewsim_transport_fastdds: only this
// directory includes Fast DDS headers.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <memory>

#include "crewsim/transport/backend.h"

namespace crewsim::transport::fastdds {

/// The backend factory registered for Vendor::kFastDds.
std::unique_ptr<ParticipantBackend> CreateParticipant(const ParticipantConfig& config);

/// Maps every Qos field to the Fast DDS policy; throws crewsim::Error on what Fast DDS
/// cannot provide (transient / persistent durability without a persistence service).
eprosima::fastdds::dds::DataWriterQos MapWriterQos(const Qos& qos);
eprosima::fastdds::dds::DataReaderQos MapReaderQos(const Qos& qos);

/// Participant QoS from deploy/network/fastdds/<profile>.xml plus what the XML cannot say
/// (empty multicast lists for loopback, the discovery-server address from the config).
eprosima::fastdds::dds::DomainParticipantQos MakeParticipantQos(const ParticipantConfig& config);

}  // namespace crewsim::transport::fastdds
