#include <array>
#include <mutex>

#include "crewsim/transport/backend.h"
#include "crewsim/util/check.h"

namespace crewsim::transport {
namespace {

struct Registry {
  std::mutex mutex;
  std::array<BackendFactory, 2> factories{};
};

// Function-local static: safe to use from other translation units' static initialisers.
Registry& GetRegistry() {
  static Registry registry;
  return registry;
}

size_t Index(Vendor v) { return v == Vendor::kFastDds ? 0 : 1; }

}  // namespace

bool RegisterBackend(Vendor vendor, BackendFactory factory) {
  Registry& r = GetRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.factories[Index(vendor)] = factory;
  return true;
}

BackendFactory FindBackend(Vendor vendor) {
  Registry& r = GetRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.factories[Index(vendor)];
}

std::unique_ptr<ParticipantBackend> CreateParticipantBackend(const ParticipantConfig& config) {
  BackendFactory f = FindBackend(config.vendor);
  CREWSIM_THROW_UNLESS(f != nullptr, "the ", VendorName(config.vendor),
                       " backend is not linked into this program (link crewsim::transport_",
                       VendorName(config.vendor), ")");
  return f(config);
}

}  // namespace crewsim::transport
