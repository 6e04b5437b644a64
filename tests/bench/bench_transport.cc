// Transport benchmark: one-way latency (p50/p99/max) and sustained rower samples/s into
// one reader, for every writer/reader vendor pair built, in one run, on the loopback
// profile, writer and reader in SEPARATE processes (in one process both vendors take
// intra-process shortcuts that a crew session never sees).
//   bench_transport [--latency-samples N] [--seconds S] [--domain D] [--pair W:R]
// For each pair the main process spawns itself as the reader (--child-reader VENDOR) and
// is the writer:
//  * latency: RowerSample with the rower_sample QoS from deploy/qos/topics.yaml (no
//    deadline) at 1 kHz (spacing far above the latency, so no queueing); the reader
//    stamps arrival - header.t_source_ns (CLOCK_REALTIME, same host); 200 warm-up samples;
//  * throughput: reliable KEEP_ALL, 8 seat instances, one writer thread writing as fast
//    as the history allows for S seconds; rate = received / (first .. last arrival).
// Results: a markdown table on stdout.
#include <csignal>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "crewsim/transport/participant.h"
#include "crewsim/util/check.h"

namespace {

using namespace crewsim;
using namespace crewsim::transport;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr int kWarmup = 200;

// Where the writer process is, for the time-bound message (set before each phase; the
// SIGALRM handler only reads it and write()s, both async-signal-safe).
const char* volatile g_phase = "start";
char g_pair[64] = "";

void OnTimeBound(int) {
  const char* parts[] = {"bench_transport: time bound reached, pair ", g_pair, ", phase ", g_phase, "\n"};
  for (const char* s : parts) {
    if (::write(STDERR_FILENO, s, std::strlen(s)) < 0) break;
  }
  ::_exit(3);
}

struct Options {
  int latency_samples = 5000;
  double seconds = 3.0;
  int domain = 220;  // 220..223: clear of the tests (2..199, Cyclone backend tests 200..215)
  std::string child_reader;  // vendor name when this process is the reader
  std::string pair;          // "W:R" runs only that writer:reader pair (e.g. fastdds:fastdds)
  int writers = 1;           // writer participants in the throughput phase
  double rate = 0.0;         // offered samples/s in all (0: a KEEP_ALL burst, as fast as it goes)
  int instances = 8;         // (boat, seat) instances per writer, a multiple of 8
};

constexpr const char* kUsage =
    "usage: bench_transport [--latency-samples N] [--seconds S] [--domain D] [--pair W:R]\n"
    "  one-way latency and sustained RowerSample/s for every writer -> reader vendor pair,\n"
    "  writer and reader in two processes, loopback profile; a markdown table on stdout.\n"
    "  --latency-samples N  samples at 1 kHz for the latency (default 5000)\n"
    "  --seconds S          length of the throughput burst (default 3)\n"
    "  --domain D           first DDS domain; pair k uses D + k (default 220)\n"
    "  --pair W:R           only this pair, W and R in {fastdds, cyclonedds}\n"
    "  --writers N          writer participants (threads) in the throughput phase, like N\n"
    "                       stations into one integrator (default 1)\n"
    "  --rate R             offered samples/s in all, paced per 1 ms, with the deployed\n"
    "                       rower_sample QoS (KEEP_LAST 64: a slow reader shows as lost);\n"
    "                       0 (default): a reliable KEEP_ALL burst as fast as it goes\n"
    "  --instances N        (boat, seat) instances per writer, multiple of 8 (default 8;\n"
    "                       512 at 51 200/s is 512 stations at 100 Hz)\n";

ParticipantConfig Config(Vendor v, int domain, const char* name) {
  ParticipantConfig c;
  c.vendor = v;
  c.domain_id = domain;
  c.network_profile = "loopback";
  c.name = name;
  return c;
}

Qos LatencyQos() {
  Qos q = Participant::TopicQos("rower_sample");
  q.deadline = 0.0;
  return q;
}
// Burst (rate 0): reliable KEEP_ALL, the writer blocks while the history is full. Paced:
// the deployed rower_sample QoS (reliable KEEP_LAST 64), so a reader that cannot keep up
// loses samples (sequence gaps) instead of slowing the writers down.
Qos ThroughputQos(double rate) {
  Qos q = Participant::TopicQos("rower_sample");
  if (rate <= 0.0) q.history = Qos::History::kKeepAll;
  q.deadline = 0.0;
  return q;
}

msg::RowerSample Sample() {
  msg::RowerSample s;
  s.boat_id = 1;
  s.seat = 1;
  s.oar_count = 2;
  s.alpha = {0.1, 0.1};
  s.phi = {-0.8, 0.8};
  s.F_handle = {300.0, 300.0};
  s.valid = msg::kRowerValidOar0 | msg::kRowerValidOar1;
  return s;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
}

// The reader process: prints one line "RESULT p50 p99 max n_lat tp_received tp_lost tp_rate".
int RunReader(const Options& o) {
  Participant p(Config(ParseVendor(o.child_reader), o.domain, "bench-reader"));
  std::mutex m;
  std::vector<double> lat;
  lat.reserve(static_cast<size_t>(o.latency_samples) + 16);
  auto rl = p.create_reader<msg::RowerSample>("bench_latency", LatencyQos(), [&](const msg::RowerSample& s) {
    const int64_t now = NowNs();
    if (s.header.seq <= kWarmup) return;
    std::lock_guard<std::mutex> lock(m);
    lat.push_back(static_cast<double>(now - s.header.t_source_ns) * 1e-3);
  });
  std::atomic<uint64_t> received{0};
  std::atomic<int64_t> first{0}, last{0};
  auto rt = p.create_reader<msg::RowerSample>("bench_throughput", ThroughputQos(o.rate), [&](const msg::RowerSample&) {
    const int64_t now = Clock::now().time_since_epoch().count();
    if (received++ == 0) first = now;
    last = now;
  });
  // Ends 1.5 s after the throughput stream stops (bounded overall).
  const auto deadline = Clock::now() + std::chrono::duration<double>(60.0 + o.seconds + o.latency_samples * 1e-3);
  while (Clock::now() < deadline) {
    std::this_thread::sleep_for(100ms);
    if (received.load() > 0 &&
        Clock::now().time_since_epoch().count() - last.load() > std::chrono::nanoseconds(1500ms).count()) {
      break;
    }
  }
  const double span = static_cast<double>(last.load() - first.load()) * 1e-9;
  std::lock_guard<std::mutex> lock(m);
  std::printf("RESULT %.1f %.1f %.1f %zu %llu %llu %.0f\n", Percentile(lat, 0.5), Percentile(lat, 0.99),
              lat.empty() ? 0.0 : *std::max_element(lat.begin(), lat.end()), lat.size(),
              static_cast<unsigned long long>(received.load()),
              static_cast<unsigned long long>(rt->status().lost),
              span > 0 ? static_cast<double>(received.load()) / span : 0.0);
  std::fflush(stdout);
  return 0;
}

// The writer side of one pair (this process) with the reader in a child process.
void RunPair(const char* self, Vendor wv, Vendor rv, int domain, const Options& o) {
  const std::string cmd = std::string(self) + " --child-reader " + std::string(VendorName(rv)) + " --domain " +
                          std::to_string(domain) + " --latency-samples " + std::to_string(o.latency_samples) +
                          " --seconds " + std::to_string(o.seconds) + " --rate " + std::to_string(o.rate);
  FILE* child = ::popen(cmd.c_str(), "r");
  CREWSIM_THROW_UNLESS(child != nullptr, "cannot start ", cmd);
  uint64_t sent = 0;
  std::snprintf(g_pair, sizeof(g_pair), "%s -> %s", std::string(VendorName(wv)).c_str(),
                std::string(VendorName(rv)).c_str());
  {
    g_phase = "discovery";
    Participant p(Config(wv, domain, "bench-writer"));
    auto wl = p.create_writer<msg::RowerSample>("bench_latency", LatencyQos());
    auto wt = p.create_writer<msg::RowerSample>("bench_throughput", ThroughputQos(o.rate));
    CREWSIM_THROW_UNLESS(wl->wait_for_readers(1, 20s) && wt->wait_for_readers(1, 20s), "reader did not match");
    std::this_thread::sleep_for(1s);  // both sides have discovered each other
    msg::RowerSample s = Sample();
    auto next = Clock::now();
    g_phase = "latency";
    for (int k = 0; k < kWarmup + o.latency_samples; ++k) {
      s.header.t_source_ns = 0;
      wl->write(s);
      next += 1ms;
      std::this_thread::sleep_until(next);
    }
    std::this_thread::sleep_for(500ms);
    // Throughput: writer 0 is this participant; writers 1.. are their own participants
    // (one per station in a session), each in its own thread, all into the one reader.
    g_phase = "throughput writers";
    std::vector<std::unique_ptr<Participant>> extra;
    std::vector<Writer<msg::RowerSample>*> writers{wt.get()};
    std::vector<std::unique_ptr<Writer<msg::RowerSample>>> extra_writers;
    for (int w = 1; w < o.writers; ++w) {
      extra.push_back(std::make_unique<Participant>(Config(wv, domain, "bench-writer-extra")));
      extra_writers.push_back(extra.back()->create_writer<msg::RowerSample>("bench_throughput", ThroughputQos(o.rate)));
      writers.push_back(extra_writers.back().get());
      CREWSIM_THROW_UNLESS(writers.back()->wait_for_readers(1, 20s), "reader did not match writer ", w);
    }
    if (o.writers > 1) std::this_thread::sleep_for(1s);
    std::atomic<uint64_t> total{0};
    const auto end = Clock::now() + std::chrono::duration<double>(o.seconds);
    std::vector<std::thread> threads;
    for (int w = 0; w < o.writers; ++w) {
      threads.emplace_back([&, w] {
        msg::RowerSample ts = Sample();
        uint64_t n = 0;
        // Paced: every 1 ms this writer's share of the offered rate, as a batch.
        const double per_ms = o.rate / 1000.0 / o.writers;
        double due = 0.0;
        auto tick = Clock::now();
        while (Clock::now() < end) {
          due += per_ms;
          const uint64_t until = o.rate > 0.0 ? static_cast<uint64_t>(due) : n + 1;
          for (; n < until; ++n) {
            // Instances (boat, seat) in turn: 8 seats x instances / 8 boats per writer.
            ts.boat_id = static_cast<uint32_t>(1 + w * 1000 + (n / 8) % static_cast<uint64_t>(o.instances / 8));
            ts.seat = static_cast<uint8_t>(1 + n % 8);
            ts.header.t_source_ns = 0;
            writers[static_cast<size_t>(w)]->write(ts);
          }
          if (o.rate > 0.0) {
            tick += 1ms;
            std::this_thread::sleep_until(tick);
          }
        }
        total += n;
      });
    }
    for (auto& t : threads) t.join();
    sent = total.load();
    g_phase = "retransmissions";
    std::this_thread::sleep_for(3s);  // keep the writer for retransmissions
    g_phase = "writer teardown";
  }
  g_phase = "reader result";
  char line[256] = {0};
  double p50 = 0, p99 = 0, mx = 0, rate = 0;
  size_t n = 0;
  unsigned long long recv = 0, lost = 0;
  bool ok = false;
  while (std::fgets(line, sizeof(line), child) != nullptr) {
    if (std::sscanf(line, "RESULT %lf %lf %lf %zu %llu %llu %lf", &p50, &p99, &mx, &n, &recv, &lost, &rate) == 7) {
      ok = true;
    }
  }
  ::pclose(child);
  CREWSIM_THROW_UNLESS(ok, "reader process gave no result");
  std::printf("| %s -> %s | %.0f | %.0f | %.0f | %zu / %d | %.0f | %llu | %llu | %llu |\n",
              std::string(VendorName(wv)).c_str(), std::string(VendorName(rv)).c_str(), p50, p99, mx, n,
              o.latency_samples, rate, static_cast<unsigned long long>(sent), recv, lost);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--latency-samples")) o.latency_samples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seconds")) o.seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--domain")) o.domain = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--child-reader")) o.child_reader = argv[i + 1];
    else if (!std::strcmp(argv[i], "--pair")) o.pair = argv[i + 1];
    else if (!std::strcmp(argv[i], "--writers")) o.writers = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--rate")) o.rate = std::max(0.0, std::atof(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--instances")) o.instances = std::max(8, std::atoi(argv[i + 1]) / 8 * 8);
    else {
      std::fprintf(stderr, "bench_transport: unknown option '%s'\n%s", argv[i], kUsage);
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::fprintf(stderr, "bench_transport: option '%s' needs a value\n%s", argv[argc - 1], kUsage);
    return 2;
  }
  try {
    if (!o.child_reader.empty()) return RunReader(o);
    std::printf("| writer -> reader (2 processes) | latency p50 (us) | p99 (us) | max (us) | latency samples "
                "received | samples/s (%s) | sent | received | lost |\n",
                o.rate > 0.0 ? "paced, KEEP_LAST 64" : "KEEP_ALL burst");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    int d = o.domain;
    const std::vector<Vendor> vendors = AvailableVendors();
    // Bounded even if a vendor's internals hang (a 2-writer KEEP_ALL Fast DDS run once spun
    // in its heartbeat thread for minutes): SIGALRM ends the process.
    const double per_pair = 60.0 + 2.0 * (o.seconds + 1e-3 * (kWarmup + o.latency_samples));
    std::fflush(stdout);
    std::signal(SIGALRM, OnTimeBound);
    ::alarm(static_cast<unsigned>(per_pair * static_cast<double>(vendors.size() * vendors.size())));
    for (Vendor wv : vendors) {
      for (Vendor rv : vendors) {
        const std::string name = std::string(VendorName(wv)) + ":" + std::string(VendorName(rv));
        if (o.pair.empty() || o.pair == name) RunPair(argv[0], wv, rv, d, o);
        ++d;
      }
    }
  } catch (const crewsim::Error& e) {
    std::fprintf(stderr, "bench_transport: %s\n", e.what());
    return 1;
  }
  return 0;
}
