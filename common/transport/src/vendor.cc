#include "crewsim/transport/vendor.h"

#include <cstdlib>
#include <string>

#include "crewsim/transport/backend.h"
#include "crewsim/util/check.h"

namespace crewsim::transport {

std::string_view VendorName(Vendor vendor) {
  switch (vendor) {
    case Vendor::kFastDds: return "fastdds";
    case Vendor::kCycloneDds: return "cyclonedds";
  }
  return "?";
}

Vendor ParseVendor(std::string_view name) {
  if (name == "fastdds" || name == "fast") return Vendor::kFastDds;
  if (name == "cyclonedds" || name == "cyclone") return Vendor::kCycloneDds;
  throw Error(util::StrCat("unknown DDS vendor '", name,
                           "': expected 'fastdds' or 'cyclonedds' (--dds or CREWSIM_DDS)"));
}

Vendor VendorFromEnv(Vendor fallback) {
  const char* env = std::getenv("CREWSIM_DDS");
  if (env == nullptr || *env == '\0') return fallback;
  return ParseVendor(env);
}

std::vector<Vendor> AvailableVendors() {
  std::vector<Vendor> out;
  for (Vendor v : {Vendor::kFastDds, Vendor::kCycloneDds}) {
    if (FindBackend(v) != nullptr) out.push_back(v);
  }
  return out;
}

}  // namespace crewsim::transport
