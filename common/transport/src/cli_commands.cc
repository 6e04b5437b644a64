// crewsim topics / crewsim echo TOPIC (and the shared flag parsing of the DDS tools).
#include "crewsim/transport/cli_commands.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "crewsim/msg/status.h"
#include "crewsim/transport/cli_options.h"
#include "crewsim/transport/erased.h"
#include "crewsim/transport/participant.h"
#include "crewsim/util/check.h"

namespace crewsim::transport {

std::vector<std::pair<std::string, msg::TypeId>> AllTopics() {
  std::vector<std::pair<std::string, msg::TypeId>> out;
  for (msg::TypeId id : msg::AllTypeIds()) {
    out.emplace_back(msg::GetTypeInfo(id).default_topic, id);
    if (id == msg::TopicTraits<msg::BoatState>::kId) out.emplace_back("boat_feedback", id);
  }
  return out;
}

msg::TypeId TypeIdForTopic(const std::string& topic) {
  std::string known;
  for (const auto& [name, id] : AllTopics()) {
    if (topic == name) return id;
    known += known.empty() ? "" : ", ";
    known += name;
  }
  throw Error(util::StrCat("unknown topic '", topic, "': crewsim topics are ", known));
}

Qos ObserverQos() {
  Qos q;
  q.reliability = Qos::Reliability::kBestEffort;
  q.durability = Qos::Durability::kVolatile;
  q.history = Qos::History::kKeepLast;
  q.depth = 1;
  q.max_samples = 100000;
  q.deadline = 0.0;
  q.liveliness = Qos::Liveliness::kAutomatic;
  q.lease_duration = 0.0;
  return q;
}

namespace {
// The whole of `v` as a number (std::stod / stol / stoi accept "2x" and throw
// std::invalid_argument on "x"); crewsim::Error naming the flag otherwise.
template <class T, class Conv>
T ParseNumber(const std::string& flag, const std::string& v, Conv conv) {
  std::size_t used = 0;
  T x{};
  try {
    x = conv(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  CREWSIM_THROW_UNLESS(!v.empty() && used == v.size(), "option ", flag, " needs a number, got '", v, "'");
  return x;
}
}  // namespace

CliOptions ParseCliOptions(int argc, char** argv, std::vector<std::string>* positional) {
  CliOptions o;
  o.config.vendor = VendorFromEnv();
  o.config.name = argc > 0 ? std::string("crewsim-") + argv[0] : "crewsim-tool";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      CREWSIM_THROW_UNLESS(i + 1 < argc, "option ", a, " needs a value");
      return argv[++i];
    };
    auto real = [&] { return ParseNumber<double>(a, value(), [](const std::string& v, std::size_t* n) { return std::stod(v, n); }); };
    auto integer = [&] { return ParseNumber<long>(a, value(), [](const std::string& v, std::size_t* n) { return std::stol(v, n); }); };
    if (a == "--dds") o.config.vendor = ParseVendor(value());
    else if (a == "--domain") o.config.domain_id = static_cast<int>(integer());
    else if (a == "--profile") o.config.network_profile = value();
    else if (a == "--partition") o.config.partition = value();
    else if (a == "--server") o.config.discovery_server = value();
    else if (a == "--bind") o.config.tcp_address = value();
    else if (a == "--count") o.count = integer();
    else if (a == "--timeout") {
      o.timeout = real();
      o.timeout_given = true;
    }
    else if (a == "--wait") o.wait = real();
    else if (a == "--rate") o.rate = real();
    else if (a == "--readers") o.readers = static_cast<int>(integer());
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--watch") o.watch = true;
    else if (a.rfind("--", 0) == 0) throw Error(util::StrCat("unknown option ", a));
    else if (positional != nullptr) positional->push_back(a);
    else throw Error(util::StrCat("unexpected argument ", a));
  }
  o.config.validate();
  util::RequirePositive("options", "--timeout", o.timeout, "s");
  util::RequireNonNegative("options", "--wait", o.wait, "s");
  util::RequirePositive("options", "--rate", o.rate, "Hz");
  return o;
}

constexpr const char* kCommonOptions =
    "  --dds fastdds|cyclonedds   vendor (default: $CREWSIM_DDS, else fastdds)\n"
    "  --domain N                 DDS domain id of the session (default 0)\n"
    "  --profile NAME             network profile: loopback (default), lan, discovery_server\n"
    "  --partition NAME           DDS partition\n"
    "  --server HOST:PORT         discovery server (discovery_server profile)\n";

bool WantsHelp(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") return true;
  }
  return false;
}

namespace {
// The flags of sub-command `cmd` into `o`; on a bad one, says so and gives the usage
// exit code (2) to return, else nullopt.
std::optional<int> ParseOrFail(const char* cmd, int argc, char** argv, std::vector<std::string>* positional,
                               CliOptions* o) {
  try {
    *o = ParseCliOptions(argc, argv, positional);
  } catch (const Error& e) {
    std::fprintf(stderr, "crewsim %s: %s\n", cmd, e.what());
    return 2;
  }
  return std::nullopt;
}
}  // namespace

int RunTopicsCommand(int argc, char** argv) {
  if (WantsHelp(argc, argv)) {
    std::printf("usage: crewsim topics [options]\n\nLists every crewsim topic of a live session with its "
                "writers, samples and rate.\n\noptions:\n%s  --wait S                   listen for S "
                "seconds (default 2)\n",
                kCommonOptions);
    return 0;
  }
  CliOptions o;
  if (const auto rc = ParseOrFail("topics", argc, argv, nullptr, &o)) return *rc;
  try {
    Participant p(o.config);
    std::vector<std::unique_ptr<ErasedReader>> readers;
    for (const auto& [name, id] : AllTopics()) {
      readers.push_back(std::make_unique<ErasedReader>(id, name, nullptr));
      p.wire_reader(*readers.back(), ObserverQos());
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(o.wait));
    std::printf("%-16s %-24s %-16s %7s %8s %9s  (%s, domain %d, %s, %.1f s)\n", "TOPIC", "TYPE", "KEYS",
                "WRITERS", "SAMPLES", "RATE_HZ", std::string(VendorName(o.config.vendor)).c_str(),
                o.config.domain_id, o.config.network_profile.c_str(), o.wait);
    for (const auto& r : readers) {
      const msg::TypeInfo& info = msg::GetTypeInfo(r->type());
      const ReaderStatus st = r->status();
      std::printf("%-16s %-24s %-16s %7d %8llu %9.1f\n", r->topic().c_str(), info.dds_type_name, info.keys,
                  st.matched_writers, static_cast<unsigned long long>(st.samples),
                  o.wait > 0 ? static_cast<double>(st.samples) / o.wait : 0.0);
    }
    readers.clear();
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "crewsim topics: %s\n", e.what());
    return 2;
  }
}

int RunEchoCommand(int argc, char** argv) {
  if (WantsHelp(argc, argv)) {
    std::printf("usage: crewsim echo TOPIC [options]\n\nPrints live samples of a topic (like ros2 topic "
                "echo); TOPIC is one of the names 'crewsim topics' lists.\n\noptions:\n%s  --count N      "
                "            stop after N samples\n  --timeout S                give up after S seconds\n"
                "  --quiet                    count only\n",
                kCommonOptions);
    return 0;
  }
  CliOptions o;
  std::vector<std::string> pos;
  msg::TypeId type{};
  try {
    o = ParseCliOptions(argc, argv, &pos);
    CREWSIM_THROW_UNLESS(pos.size() == 1, "usage: echo TOPIC [--dds fastdds|cyclonedds] [--domain N] "
                                          "[--profile P] [--count N] [--timeout S]");
    type = TypeIdForTopic(pos[0]);
  } catch (const Error& e) {
    std::fprintf(stderr, "crewsim echo: %s\n", e.what());
    return 2;
  }
  try {
    Participant p(o.config);
    const msg::TypeInfo& info = msg::GetTypeInfo(type);
    std::mutex mutex;
    std::atomic<long> printed{0};
    const std::string topic = pos[0];
    ErasedReader reader(type, topic, [&](const void* s) {
      std::lock_guard<std::mutex> lock(mutex);
      if (printed.load() >= o.count) return;
      msg::SampleHeader h = *info.header(const_cast<void*>(s));
      const double latency_us = static_cast<double>(NowNs() - h.t_source_ns) * 1e-3;
      if (!o.quiet) {
        std::cout << "--- " << topic << " #" << printed.load() + 1 << " seq " << h.seq
                  << " writer " << std::hex << h.writer_id << std::dec << " age " << std::fixed
                  << std::setprecision(0) << latency_us << " us\n";
        std::cout.unsetf(std::ios::fixed);
        info.print_sample(std::cout, s);
        std::cout.flush();
      }
      ++printed;
    });
    p.wire_reader(reader, Participant::TopicQos(topic));
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout);
    while (printed.load() < o.count && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    reader.shutdown();
    const ReaderStatus st = reader.status();
    std::fprintf(stderr, "crewsim echo: %ld samples printed, %llu received, %llu lost (%s)\n",
                 printed.load(), static_cast<unsigned long long>(st.samples),
                 static_cast<unsigned long long>(st.lost), std::string(VendorName(o.config.vendor)).c_str());
    return printed.load() >= o.count ? 0 : 1;
  } catch (const Error& e) {
    std::fprintf(stderr, "crewsim echo: %s\n", e.what());
    return 2;
  }
}

const char* ProcessStateName(std::uint8_t state) {
  switch (state) {
    case msg::kProcStarting: return "starting";
    case msg::kProcRunning: return "running";
    case msg::kProcDegraded: return "degraded";
    case msg::kProcStopping: return "stopping";
    default: return "unknown";
  }
}

int RunStatusCommand(int argc, char** argv) {
  if (WantsHelp(argc, argv)) {
    std::printf("usage: crewsim status [options]\n\nOne line per process of a live session, from the "
                "`status` heartbeat every process sends once a second: role, state, pid, uptime, age of "
                "the last heartbeat and a short note. With --watch, a process whose last heartbeat is "
                "older than the 3 s lease shows as silent (hung, killed, or its host unreachable).\n\n"
                "options:\n%s"
                "  --wait S                   listen for S seconds before the first table (default 2)\n"
                "  --watch                    then print the table again every second, until Ctrl-C\n"
                "  --timeout S                with --watch: stop after S seconds\n",
                kCommonOptions);
    return 0;
  }
  CliOptions o;
  if (const auto rc = ParseOrFail("status", argc, argv, nullptr, &o)) return *rc;
  try {
    Participant p(o.config);
    std::mutex mutex;
    std::map<std::string, msg::Status> latest;  // by process key: the newest heartbeat
    // The deployed QoS (reliable, transient local): each live process's latest
    // heartbeat arrives at once, the rest as they are sent.
    auto reader = p.create_reader<msg::Status>([&](const msg::Status& s) {
      std::lock_guard<std::mutex> lock(mutex);
      auto [it, fresh] = latest.try_emplace(s.process, s);
      if (!fresh && s.header.t_source_ns >= it->second.header.t_source_ns) it->second = s;
    });
    const double lease_s = Participant::TopicQos("status").lease_duration;
    auto print_table = [&] {
      std::lock_guard<std::mutex> lock(mutex);
      const std::int64_t now = NowNs();
      std::printf("%-32s %-12s %-9s %8s %10s %7s  %s   (%s, domain %d)\n", "PROCESS", "ROLE", "STATE", "PID",
                  "UPTIME_S", "LAST_S", "DETAIL", std::string(VendorName(o.config.vendor)).c_str(),
                  o.config.domain_id);
      for (const auto& [key, s] : latest) {
        const double age_s = static_cast<double>(now - s.header.t_source_ns) * 1e-9;
        const bool silent = lease_s > 0.0 && age_s > lease_s && s.state != msg::kProcStopping;
        std::printf("%-32s %-12s %-9s %8u %10.1f %7.1f  %s\n", key.c_str(), s.role.c_str(),
                    silent ? "silent" : ProcessStateName(s.state), s.pid, s.uptime, age_s, s.detail.c_str());
      }
      std::fflush(stdout);
      return !latest.empty();
    };
    std::this_thread::sleep_for(std::chrono::duration<double>(o.wait));
    bool heard = print_table();
    if (o.watch) {
      // Until Ctrl-C, or --timeout s if given: a process that stops beating turns silent.
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout);
      while (!o.timeout_given || std::chrono::steady_clock::now() < end) {
        std::this_thread::sleep_for(std::chrono::seconds(1));
        std::printf("\n");
        heard = print_table() || heard;
      }
    }
    reader.reset();
    if (!heard) {
      std::fprintf(stderr, "crewsim status: no process heard on domain %d (%s)\n", o.config.domain_id,
                   std::string(VendorName(o.config.vendor)).c_str());
      return 1;
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "crewsim status: %s\n", e.what());
    return 2;
  }
}

}  // namespace crewsim::transport
