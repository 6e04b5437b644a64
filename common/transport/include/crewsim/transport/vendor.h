// DDS vendor selection: `--dds fastdds|cyclonedds` or the environment variable CREWSIM_DDS.
#pragma once

#include <string_view>
#include <vector>

namespace crewsim::transport {

/// The DDS implementations crewsim has a backend for.
enum class Vendor { kFastDds, kCycloneDds };

/// "fastdds" or "cyclonedds".
std::string_view VendorName(Vendor vendor);

/// Parses "fastdds" or "cyclonedds" (also "fast", "cyclone"); throws crewsim::Error
/// naming the accepted values otherwise.
Vendor ParseVendor(std::string_view name);

/// The vendor named by the environment variable CREWSIM_DDS, or `fallback` when it is unset
/// or empty. Throws crewsim::Error when it is set to an unknown name.
Vendor VendorFromEnv(Vendor fallback = Vendor::kFastDds);

/// The vendors whose backend is linked into (registered in) this program.
std::vector<Vendor> AvailableVendors();

}  // namespace crewsim::transport
