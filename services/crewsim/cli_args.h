// Minimal GNU-style flag parsing for crewsim subcommands: --name VALUE,
// --name=VALUE and boolean --name. Unknown flags and bad numbers are usage
// errors (exit code 2) with a one-line message naming the flag.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace crewsim::cli {

/// Thrown for command-line mistakes; mains print it and exit with kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

struct FlagSpec {
  std::string name;   ///< without the leading dashes
  bool takes_value = true;
};

class Args {
 public:
  /// Parses argv[first..argc); positional arguments are kept in order.
  Args(int argc, char** argv, int first, const std::vector<FlagSpec>& specs);
  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> String(const std::string& name) const;
  /// The flag's value as a finite number; UsageError names the flag otherwise.
  std::optional<double> Number(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

}  // namespace crewsim::cli
