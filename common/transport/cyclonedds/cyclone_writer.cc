#include "cyclone_entities.h"
#include "cyclone_qos.h"

namespace crewsim::transport::cyclonedds {
namespace {

CycloneWriter* Self(void* arg) { return static_cast<CycloneWriter*>(arg); }

void OnPublicationMatched(dds_entity_t, const dds_publication_matched_status_t st, void* arg) {
  Self(arg)->report(StatusEvent::kMatched, st.current_count);
}
void OnOfferedDeadlineMissed(dds_entity_t, const dds_offered_deadline_missed_status_t st, void* arg) {
  Self(arg)->report(StatusEvent::kDeadlineMissed, st.total_count);
}
void OnLivelinessLost(dds_entity_t, const dds_liveliness_lost_status_t st, void* arg) {
  Self(arg)->report(StatusEvent::kLivelinessLost, st.total_count);
}

/// Releases what ToVendor allocated (sequence buffers), also when it threw.
struct VendorSampleGuard {
  const msg::cyclonedds::TypeOps& ops;
  void* vendor;
  ~VendorSampleGuard() { ops.release_vendor(vendor); }
};

}  // namespace

CycloneWriter::CycloneWriter(dds_entity_t participant, dds_entity_t publisher, dds_entity_t topic,
                             msg::TypeId type, const std::string& topic_name, const Qos& qos,
                             StatusFn on_status)
    : ops_(msg::cyclonedds::GetTypeOps(type)),
      topic_name_(topic_name),
      participant_(participant),
      liveliness_(qos.liveliness),
      on_status_(std::move(on_status)),
      storage_(ops_.vendor_size + alignof(std::max_align_t), 0) {
  // One zeroed, max-aligned vendor sample reused by every write (no per-write heap
  // use beyond the sequence buffers ToVendor needs).
  void* p = storage_.data();
  size_t space = storage_.size();
  vendor_ = std::align(alignof(std::max_align_t), ops_.vendor_size, p, space);

  QosPtr q = MakeEntityQos(qos);
  dds_listener_t* l = dds_create_listener(this);
  dds_lset_publication_matched(l, OnPublicationMatched);
  dds_lset_offered_deadline_missed(l, OnOfferedDeadlineMissed);
  dds_lset_liveliness_lost(l, OnLivelinessLost);
  {
    const LocalWriteScope local;  // durable samples may reach a local reader right here
    writer_ = dds_create_writer(publisher, topic, q.get(), l);
  }
  dds_delete_listener(l);
  CheckRc(writer_, "dds_create_writer('", topic_name_, "')");
}

CycloneWriter::~CycloneWriter() {
  // Detach the listener first (waits for a callback in progress), so no status event
  // reaches the neutral WriterBase while it is being destroyed; then delete.
  dds_set_listener(writer_, nullptr);
  const LocalWriteScope local;  // unregistering delivers to local readers
  dds_delete(writer_);
}

void CycloneWriter::report(StatusEvent event, int64_t value) const {
  if (on_status_) on_status_(event, value);
}

void CycloneWriter::write(const void* neutral_sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  VendorSampleGuard guard{ops_, vendor_};
  ops_.to_vendor(neutral_sample, vendor_);
  dds_return_t rc = 0;
  {
    const LocalWriteScope local;
    rc = dds_write(writer_, vendor_);
  }
  if (rc == DDS_RETCODE_TIMEOUT) {
    throw Error(util::StrCat("Cyclone DDS: write on '", topic_name_, "' timed out after ",
                             kMaxBlockingTime,
                             " s (reliable writer history or a reader's resource limits full)"));
  }
  CheckRc(rc, "dds_write('", topic_name_, "')");
}

void CycloneWriter::dispose(const void* neutral_sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  VendorSampleGuard guard{ops_, vendor_};
  ops_.to_vendor(neutral_sample, vendor_);
  const LocalWriteScope local;
  CheckRc(dds_dispose(writer_, vendor_), "dds_dispose('", topic_name_, "')");
}

void CycloneWriter::assert_liveliness() {
  // MANUAL_BY_PARTICIPANT is asserted on the participant, the other kinds per writer.
  const dds_entity_t e =
      liveliness_ == Qos::Liveliness::kManualByParticipant ? participant_ : writer_;
  CheckRc(dds_assert_liveliness(e), "dds_assert_liveliness('", topic_name_, "')");
}

bool CycloneWriter::wait_for_acknowledgments(double timeout_s) {
  const dds_return_t rc = dds_wait_for_acks(writer_, static_cast<dds_duration_t>(timeout_s * 1e9));
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  CheckRc(rc, "dds_wait_for_acks('", topic_name_, "')");
  return true;
}

int CycloneWriter::matched_readers() const {
  dds_publication_matched_status_t st{};
  CheckRc(dds_get_publication_matched_status(writer_, &st), "dds_get_publication_matched_status('",
          topic_name_, "')");
  return static_cast<int>(st.current_count);
}

}  // namespace crewsim::transport::cyclonedds
