#include "cyclone_qos.h"

#include <cmath>
#include <limits>

namespace crewsim::transport::cyclonedds {

dds_duration_t ToDuration(double seconds) {
  util::RequireNonNegative("Cyclone duration", "seconds", seconds, "s");
  if (seconds == 0.0) return DDS_INFINITY;
  const double ns = std::round(seconds * 1e9);
  CREWSIM_THROW_UNLESS(ns < 9.0e18, "Cyclone duration ", seconds, " s does not fit in int64 ns");
  return static_cast<dds_duration_t>(ns);
}

QosPtr MakeEntityQos(const Qos& qos) {
  qos.validate();
  QosPtr q(dds_create_qos());
  dds_qos_t* p = q.get();

  // reliability (+ the blocking time of a reliable write on a full history)
  dds_qset_reliability(p,
                       qos.reliability == Qos::Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                                      : DDS_RELIABILITY_BEST_EFFORT,
                       ToDuration(kMaxBlockingTime));

  // durability: only what DDS offers without a separate durability service
  switch (qos.durability) {
    case Qos::Durability::kVolatile: dds_qset_durability(p, DDS_DURABILITY_VOLATILE); break;
    case Qos::Durability::kTransientLocal:
      dds_qset_durability(p, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case Qos::Durability::kTransient:
    case Qos::Durability::kPersistent:
      throw Error(util::StrCat("Qos.durability = ", ToString(qos.durability),
                               ": the Cyclone DDS backend maps only volatile and transient_local "
                               "(transient/persistent need a durability service crewsim does not run)"));
  }

  // history and resource limits
  const bool keep_all = qos.history == Qos::History::kKeepAll;
  dds_qset_history(p, keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                   keep_all ? 1 : qos.depth);
  const int32_t per_instance = keep_all ? qos.max_samples : qos.depth;
  dds_qset_resource_limits(p, qos.max_samples, DDS_LENGTH_UNLIMITED, per_instance);
  // The history a TRANSIENT_LOCAL writer keeps for late joiners: Cyclone sizes it from
  // the durability service policy (not from history), so it must match history.
  dds_qset_durability_service(p, 0, keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                              keep_all ? 1 : qos.depth, qos.max_samples, DDS_LENGTH_UNLIMITED,
                              per_instance);

  // deadline and liveliness (0 s = infinite in the neutral Qos)
  dds_qset_deadline(p, ToDuration(qos.deadline));
  dds_liveliness_kind_t kind = DDS_LIVELINESS_AUTOMATIC;
  switch (qos.liveliness) {
    case Qos::Liveliness::kAutomatic: kind = DDS_LIVELINESS_AUTOMATIC; break;
    case Qos::Liveliness::kManualByParticipant: kind = DDS_LIVELINESS_MANUAL_BY_PARTICIPANT; break;
    case Qos::Liveliness::kManualByTopic: kind = DDS_LIVELINESS_MANUAL_BY_TOPIC; break;
  }
  dds_qset_liveliness(p, kind, ToDuration(qos.lease_duration));

  // Classic CDR only: Fast DDS 2.9 (fastcdr 1.0) neither sends nor checks XCDR2, and a
  // Cyclone XCDR2 writer never matches it. Cyclone 0.10 accepts XCDR1 for @final types
  // only (create_topic fails with "Bad Parameter" for @appendable / @mutable).
  const dds_data_representation_id_t xcdr1[1] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(p, 1, xcdr1);

  // The remaining policies, set to the DDS-spec values crewsim relies on.
  dds_qset_ownership(p, DDS_OWNERSHIP_SHARED);
  dds_qset_destination_order(p, DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
  dds_qset_lifespan(p, DDS_INFINITY);
  dds_qset_latency_budget(p, 0);
  dds_qset_transport_priority(p, 0);
  dds_qset_writer_data_lifecycle(p, true);
  dds_qset_reader_data_lifecycle(p, DDS_INFINITY, DDS_INFINITY);
  dds_qset_time_based_filter(p, 0);
  dds_qset_ignorelocal(p, DDS_IGNORELOCAL_NONE);
  dds_qset_type_consistency(p, DDS_TYPE_CONSISTENCY_DISALLOW_TYPE_COERCION, true, true, false,
                            false, false);
  return q;
}

QosPtr MakeGroupQos(const std::string& partition) {
  QosPtr q(dds_create_qos());
  if (partition.empty()) {
    dds_qset_partition(q.get(), 0, nullptr);  // the default ("") partition
  } else {
    dds_qset_partition1(q.get(), partition.c_str());
  }
  dds_qset_presentation(q.get(), DDS_PRESENTATION_INSTANCE, false, false);
  return q;
}

}  // namespace crewsim::transport::cyclonedds
