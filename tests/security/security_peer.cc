// A DDS participant in its own process for the security tests (Cyclone DDS 0.10 holds one
// local permissions document per domain and process, so every identity of a test but one
// runs here). Writes and/or reads RowerSample on `rower_sample` (or, --topic boat_state,
// BoatState of boat --boat N with speed = F) in one partition and prints one line:
//   peer: created=<0|1> matched_readers=<max> matched_writers=<max> received=<n> counted=<n>
//         max_force=<N> lat_p50_us=<us> lat_p99_us=<us> cpu_s=<s>
// (created=0 with the reason when the identity may not create the reader or writer).
//   security_peer --dds V --domain N [--pki DIR --identity NAME] --partition P
//                 (--write F | --read | --write F --read) --seconds S [--expect K]
//                 [--topic rower_sample|boat_state] [--boat N]
// --write F: writes samples with F_handle[0] = F at --rate Hz (default 50); --expect K: a reader stops once
// it has K samples (else it runs --seconds); --count F: counted= the samples read with
// F_handle[0] = F. Latency: arrival (reader callback) minus header.t_source_ns (the
// write), both CLOCK_REALTIME on this host; cpu_s: the process's user + system time.
#include <chrono>
#include <cstdio>
#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "crewsim/msg/boat_state.h"
#include "crewsim/msg/rower_sample.h"
#include "crewsim/security/pki_directory.h"
#include "crewsim/transport/participant.h"
#include "crewsim/util/check.h"

using namespace crewsim;

namespace {
struct Args {
  std::string dds = "fastdds", pki, identity = "peer", partition, topic = "rower_sample";
  std::uint32_t boat = 1;
  int domain = 0;
  double write_force = -1.0;
  bool read = false;
  double seconds = 5.0;
  int expect = 0;
  double count_force = -1.0;
  double rate_hz = 50.0;
};

// What the reader's callback saw (latency: arrival minus the writer's header.t_source_ns).
struct Seen {
  std::mutex mu;
  std::uint64_t received = 0, counted = 0;
  double max_force = 0.0;
  std::vector<double> latency_us;
};

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

double CpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

Args Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--read") {
      a.read = true;
      continue;
    }
    if (i + 1 >= argc) throw Error("security_peer: " + k + " needs a value");
    const std::string v = argv[++i];
    if (k == "--dds") a.dds = v;
    else if (k == "--domain") a.domain = std::stoi(v);
    else if (k == "--pki") a.pki = v;
    else if (k == "--identity") a.identity = v;
    else if (k == "--partition") a.partition = v;
    else if (k == "--write") a.write_force = std::stod(v);
    else if (k == "--seconds") a.seconds = std::stod(v);
    else if (k == "--expect") a.expect = std::stoi(v);
    else if (k == "--count") a.count_force = std::stod(v);
    else if (k == "--rate") a.rate_hz = std::stod(v);
    else if (k == "--topic") a.topic = v;
    else if (k == "--boat") a.boat = static_cast<std::uint32_t>(std::stoul(v));
    else throw Error("security_peer: unknown flag " + k);
  }
  return a;
}

double ValueOf(const msg::RowerSample& s) { return s.F_handle[0]; }
double ValueOf(const msg::BoatState& b) { return b.speed; }

void Fill(msg::RowerSample* s, const Args& a, int i) {
  s->boat_id = a.boat;
  s->seat = 1;
  s->t = static_cast<double>(i) / a.rate_hz;
  s->F_handle = {a.write_force, 0.0};
}
void Fill(msg::BoatState* b, const Args& a, int i) {
  b->boat_id = a.boat;
  b->t = static_cast<double>(i) / a.rate_hz;
  b->speed = a.write_force;
}

// The peer's reader and/or writer of T on a.topic, its loop and its result line.
template <class T>
int RunPeer(transport::Participant& p, const Args& a) {
  transport::Qos q = transport::Participant::TopicQos(a.topic);
  q.partition = a.partition;
  Seen seen;
  std::unique_ptr<transport::Reader<T>> r;
  std::unique_ptr<transport::Writer<T>> w;
  try {
    if (a.read) {
      r = p.create_reader<T>(a.topic, q, [&seen, &a](const T& s) {
        const double lat_us = 1e-3 * static_cast<double>(transport::NowNs() - s.header.t_source_ns);
        std::lock_guard<std::mutex> lock(seen.mu);
        ++seen.received;
        if (ValueOf(s) == a.count_force) ++seen.counted;
        seen.max_force = std::max(seen.max_force, ValueOf(s));
        if (seen.latency_us.size() < 1000000) seen.latency_us.push_back(lat_us);
      });
    }
    if (a.write_force >= 0.0) w = p.create_writer<T>(a.topic, q);
  } catch (const std::exception& e) {
    std::printf("peer: created=0 reason=%s\n", e.what());
    return 0;
  }
  int max_r = 0, max_w = 0;
  const auto period = std::chrono::duration<double>(1.0 / a.rate_hz);
  const auto t0 = std::chrono::steady_clock::now();
  const auto end = t0 + std::chrono::duration<double>(a.seconds);
  for (int i = 0; std::chrono::steady_clock::now() < end; ++i) {
    if (w) {
      T s{};
      Fill(&s, a, i);
      w->write(s);
      max_r = std::max(max_r, w->matched_readers());
    }
    if (r) {
      max_w = std::max(max_w, r->matched_writers());
      std::lock_guard<std::mutex> lock(seen.mu);
      if (a.expect > 0 && seen.received >= static_cast<std::uint64_t>(a.expect)) break;
    }
    std::this_thread::sleep_until(t0 + (i + 1) * std::chrono::duration_cast<std::chrono::nanoseconds>(period));
  }
  r.reset();  // no callback from here on
  std::printf("peer: created=1 matched_readers=%d matched_writers=%d received=%llu counted=%llu max_force=%g "
              "lat_p50_us=%.1f lat_p99_us=%.1f cpu_s=%.3f\n",
              max_r, max_w, static_cast<unsigned long long>(seen.received),
              static_cast<unsigned long long>(seen.counted), seen.max_force, Percentile(seen.latency_us, 0.5),
              Percentile(seen.latency_us, 0.99), CpuSeconds());
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = Parse(argc, argv);
    transport::ParticipantConfig c;
    c.vendor = transport::ParseVendor(a.dds);
    c.domain_id = a.domain;
    c.name = a.identity;
    if (!a.pki.empty()) c.security = security::SecurityFilesFor(a.pki, a.identity);
    transport::Participant p(c);
    if (a.topic == "boat_state") return RunPeer<msg::BoatState>(p, a);
    if (a.topic != "rower_sample") throw Error("security_peer: --topic " + a.topic + ": rower_sample or boat_state");
    return RunPeer<msg::RowerSample>(p, a);
  } catch (const std::exception& e) {
    std::printf("peer: error %s\n", e.what());
    return 1;
  }
}
