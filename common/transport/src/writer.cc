#include "crewsim/transport/writer.h"

#include <random>

namespace crewsim::transport {

uint64_t NewWriterId() {
  static std::mutex mutex;
  static std::mt19937_64 rng{std::random_device{}() ^
                             static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count())};
  std::lock_guard<std::mutex> lock(mutex);
  uint64_t id = 0;
  while (id == 0) id = rng();
  return id;
}

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

WriterStatus WriterBase::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  WriterStatus s = status_;
  s.matched_readers = backend_->matched_readers();
  return s;
}

bool WriterBase::wait_for_readers(int n, std::chrono::duration<double> timeout) const {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (backend_->matched_readers() < n) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

void WriterBase::on_status(StatusEvent event, int64_t value) {
  std::lock_guard<std::mutex> lock(mutex_);
  switch (event) {
    case StatusEvent::kMatched: status_.matched_readers = static_cast<int>(value); break;
    case StatusEvent::kDeadlineMissed: status_.deadline_missed = static_cast<uint64_t>(value); break;
    case StatusEvent::kLivelinessLost: status_.liveliness_lost = static_cast<uint64_t>(value); break;
    case StatusEvent::kLivelinessChanged: break;
  }
}

uint64_t WriterBase::write_erased(void* sample) {
  msg::SampleHeader* h = msg::GetTypeInfo(type_).header(sample);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    h->seq = ++seq_;
    ++status_.written;
  }
  h->writer_id = writer_id_;
  if (h->t_source_ns == 0) h->t_source_ns = NowNs();
  backend_->write(sample);
  return h->seq;
}

}  // namespace crewsim::transport
