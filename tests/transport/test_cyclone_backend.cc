// Cyclone DDS backend tests beyond the vendor-parameterised conformance suite:
// the explicit QoS mapping (read back with dds_qget_*), the errors the backend must
// throw, and loopback behaviour (burst without loss, late joiners, deadline,
// liveliness, partitions, a second process). Domain ids 200..217 belong to this file (transport_test_util.h DomainFor() uses 2..199).
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <array>
#include <vector>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "../../common/transport/cyclonedds/cyclone_qos.h"
#include "crewsim/transport/participant.h"
#include "crewsim/util/check.h"

extern char** environ;

namespace crewsim::transport {
namespace {

using namespace std::chrono_literals;
using msg::RaceState;
using msg::RowerSample;

ParticipantConfig Config(int domain, std::string partition = "") {
  ParticipantConfig c;
  c.vendor = Vendor::kCycloneDds;
  c.domain_id = domain;
  c.partition = std::move(partition);
  c.name = "test_cyclone_backend";
  return c;
}

Qos ReliableKeepAll() {
  Qos q;
  q.reliability = Qos::Reliability::kReliable;
  q.durability = Qos::Durability::kVolatile;
  q.history = Qos::History::kKeepAll;
  q.max_samples = 100000;
  return q;
}

RowerSample Rower(uint32_t boat, uint8_t seat, double t) {
  RowerSample s;
  s.boat_id = boat;
  s.seat = seat;
  s.t = t;
  s.oar_count = 2;
  s.alpha = {0.1, -0.1};
  s.phi = {-0.9, 0.9};
  s.F_handle = {300.0, 310.0};
  s.valid = msg::kRowerValidOar0 | msg::kRowerValidOar1;
  return s;
}

TEST(CycloneBackend, IsRegistered) {
  EXPECT_NE(FindBackend(Vendor::kCycloneDds), nullptr);
  const auto v = AvailableVendors();
  EXPECT_NE(std::find(v.begin(), v.end(), Vendor::kCycloneDds), v.end());
}

TEST(CycloneBackend, QosMappingIsExplicit) {
  Qos q;
  q.reliability = Qos::Reliability::kReliable;
  q.durability = Qos::Durability::kTransientLocal;
  q.history = Qos::History::kKeepLast;
  q.depth = 7;
  q.max_samples = 500;
  q.deadline = 0.25;
  q.liveliness = Qos::Liveliness::kManualByTopic;
  q.lease_duration = 1.5;
  cyclonedds::QosPtr c = cyclonedds::MakeEntityQos(q);

  dds_reliability_kind_t rk{};
  dds_duration_t blocking = 0;
  ASSERT_TRUE(dds_qget_reliability(c.get(), &rk, &blocking));
  EXPECT_EQ(rk, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(blocking, DDS_SECS(2));
  dds_durability_kind_t dk{};
  ASSERT_TRUE(dds_qget_durability(c.get(), &dk));
  EXPECT_EQ(dk, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_history_kind_t hk{};
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(c.get(), &hk, &depth));
  EXPECT_EQ(hk, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 7);
  int32_t ms = 0, mi = 0, mspi = 0;
  ASSERT_TRUE(dds_qget_resource_limits(c.get(), &ms, &mi, &mspi));
  EXPECT_EQ(ms, 500);
  EXPECT_EQ(mi, DDS_LENGTH_UNLIMITED);
  EXPECT_EQ(mspi, 7);
  dds_duration_t cleanup = -1;
  dds_history_kind_t dshk{};
  int32_t dsdepth = 0, dsms = 0, dsmi = 0, dsmspi = 0;
  ASSERT_TRUE(dds_qget_durability_service(c.get(), &cleanup, &dshk, &dsdepth, &dsms, &dsmi, &dsmspi));
  EXPECT_EQ(dshk, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(dsdepth, 7);
  dds_duration_t deadline = 0;
  ASSERT_TRUE(dds_qget_deadline(c.get(), &deadline));
  EXPECT_EQ(deadline, DDS_MSECS(250));
  dds_liveliness_kind_t lk{};
  dds_duration_t lease = 0;
  ASSERT_TRUE(dds_qget_liveliness(c.get(), &lk, &lease));
  EXPECT_EQ(lk, DDS_LIVELINESS_MANUAL_BY_TOPIC);
  EXPECT_EQ(lease, DDS_MSECS(1500));
  uint32_t nrep = 0;
  dds_data_representation_id_t* reps = nullptr;
  ASSERT_TRUE(dds_qget_data_representation(c.get(), &nrep, &reps));
  ASSERT_EQ(nrep, 1u);
  EXPECT_EQ(reps[0], DDS_DATA_REPRESENTATION_XCDR1);
  dds_free(reps);

  // Zero means infinite; KEEP_ALL and BEST_EFFORT / VOLATILE / the participant kind.
  q.reliability = Qos::Reliability::kBestEffort;
  q.durability = Qos::Durability::kVolatile;
  q.history = Qos::History::kKeepAll;
  q.deadline = 0.0;
  q.lease_duration = 0.0;
  q.liveliness = Qos::Liveliness::kManualByParticipant;
  c = cyclonedds::MakeEntityQos(q);
  ASSERT_TRUE(dds_qget_reliability(c.get(), &rk, &blocking));
  EXPECT_EQ(rk, DDS_RELIABILITY_BEST_EFFORT);
  ASSERT_TRUE(dds_qget_durability(c.get(), &dk));
  EXPECT_EQ(dk, DDS_DURABILITY_VOLATILE);
  ASSERT_TRUE(dds_qget_history(c.get(), &hk, &depth));
  EXPECT_EQ(hk, DDS_HISTORY_KEEP_ALL);
  ASSERT_TRUE(dds_qget_resource_limits(c.get(), &ms, &mi, &mspi));
  EXPECT_EQ(mspi, 500);
  ASSERT_TRUE(dds_qget_deadline(c.get(), &deadline));
  EXPECT_EQ(deadline, DDS_INFINITY);
  ASSERT_TRUE(dds_qget_liveliness(c.get(), &lk, &lease));
  EXPECT_EQ(lk, DDS_LIVELINESS_MANUAL_BY_PARTICIPANT);
  EXPECT_EQ(lease, DDS_INFINITY);
}

TEST(CycloneBackend, UnmappableQosThrows) {
  Qos q;
  q.durability = Qos::Durability::kTransient;
  EXPECT_THROW(cyclonedds::MakeEntityQos(q), Error);
  q.durability = Qos::Durability::kPersistent;
  EXPECT_THROW(cyclonedds::MakeEntityQos(q), Error);
  Participant p(Config(200));
  EXPECT_THROW(p.create_writer<RowerSample>("cyc_unmappable", q), Error);
  EXPECT_THROW(p.create_reader<RowerSample>("cyc_unmappable", q), Error);
}

TEST(CycloneBackend, ProfileErrorsThrow) {
  ParticipantConfig c = Config(201);
  c.network_profile = "discovery_server";
  EXPECT_THROW(Participant{c}, Error);
  c = Config(201);
  c.discovery_server = "127.0.0.1:11811";
  EXPECT_THROW(Participant{c}, Error);
  c = Config(201);
  c.tcp_address = "127.0.0.1";
  EXPECT_THROW(Participant{c}, Error);
  c = Config(201);
  c.deploy_dir = "/nonexistent/crewsim/deploy";
  EXPECT_THROW(Participant{c}, Error);
}

TEST(CycloneBackend, TopicTypeClashThrows) {
  Participant p(Config(202));
  auto w = p.create_writer<RowerSample>("cyc_clash", ReliableKeepAll());
  EXPECT_THROW(p.create_reader<RaceState>("cyc_clash", ReliableKeepAll()), Error);
}

TEST(CycloneBackend, BurstOf10000ReliableKeepAllArrivesWithoutLoss) {
  Participant pw(Config(203));
  Participant pr(Config(203));
  auto r = pr.create_reader<RowerSample>("cyc_burst", ReliableKeepAll());
  auto w = pw.create_writer<RowerSample>("cyc_burst", ReliableKeepAll());
  ASSERT_TRUE(w->wait_for_readers(1, 5s));
  constexpr int kN = 10000;
  for (int i = 0; i < kN; ++i) w->write(Rower(1, static_cast<uint8_t>(1 + i % 8), i * 0.01));
  ASSERT_TRUE(r->wait_for_samples(kN, 20s)) << r->status().samples;
  const ReaderStatus st = r->status();
  EXPECT_EQ(st.samples, static_cast<uint64_t>(kN));
  EXPECT_EQ(st.lost, 0u);
  EXPECT_EQ(st.duplicates, 0u);
  EXPECT_EQ(st.writers_seen, 1u);
  // DDS orders samples per instance only; the reader delivers each take (up to 256) in
  // source-timestamp order, so a burst may interleave seats differently across takes.
  const auto all = r->take_all();
  ASSERT_EQ(all.size(), static_cast<size_t>(kN));
  std::vector<bool> seen(kN + 1, false);
  std::array<uint64_t, 9> last_seq_of_seat{};
  for (const RowerSample& got : all) {
    const uint64_t seq = got.header.seq;
    ASSERT_TRUE(seq >= 1 && seq <= static_cast<uint64_t>(kN) && !seen[seq]) << seq;
    seen[seq] = true;
    ASSERT_GT(seq, last_seq_of_seat[got.seat]) << "per-instance order broken at seat " << int{got.seat};
    last_seq_of_seat[got.seat] = seq;
    // every field survives the two conversions
    const int i = static_cast<int>(seq) - 1;
    RowerSample s = Rower(1, static_cast<uint8_t>(1 + i % 8), i * 0.01);
    s.header = got.header;
    ASSERT_EQ(got, s) << "sample " << i;
  }
  RecordProperty("reordered_across_instances", std::to_string(st.reordered));
}

// Cyclone delivers a same-process writer's samples inside its dds_write(); the
// backend hands those to the reader's own thread, so a callback never runs on the
// thread of a writer (which holds the writer's lock and may be a real-time loop).
TEST(CycloneBackend, LocalWriterNeverRunsReaderCallbacksOnItsThread) {
  Participant pw(Config(212));
  Participant pr(Config(212));
  std::mutex mu;
  std::set<std::thread::id> callback_threads;
  auto r = pr.create_reader<RowerSample>("cyc_local", ReliableKeepAll(), [&](const RowerSample&) {
    std::lock_guard<std::mutex> l(mu);
    callback_threads.insert(std::this_thread::get_id());
  });
  auto w = pw.create_writer<RowerSample>("cyc_local", ReliableKeepAll());
  ASSERT_TRUE(w->wait_for_readers(1, 5s));
  constexpr int kN = 500;
  for (int i = 0; i < kN; ++i) w->write(Rower(1, static_cast<uint8_t>(1 + i % 8), i * 0.01));
  ASSERT_TRUE(r->wait_for_samples(kN, 20s)) << r->status().samples;
  std::lock_guard<std::mutex> l(mu);
  EXPECT_FALSE(callback_threads.empty());
  EXPECT_EQ(callback_threads.count(std::this_thread::get_id()), 0u) << "a reader callback ran inside dds_write()";
  EXPECT_EQ(r->status().lost, 0u);
}

TEST(CycloneBackend, SequencesRoundTrip) {
  Participant p(Config(204));
  auto r = p.create_reader<RaceState>("cyc_seq", ReliableKeepAll());
  auto w = p.create_writer<RaceState>("cyc_seq", ReliableKeepAll());
  ASSERT_TRUE(w->wait_for_readers(1, 5s));
  RaceState s;
  s.race_id = 3;
  s.lane_count = 6;
  s.finish_order.resize(3);
  for (size_t i = 0; i < 3; ++i) s.finish_order[i].lane = static_cast<uint8_t>(i + 1);
  w->write(s);
  s.finish_order.clear();
  w->write(s);
  ASSERT_TRUE(r->wait_for_samples(2, 5s));
  const auto got = r->take_all();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].finish_order.size(), 3u);
  EXPECT_EQ(got[0].finish_order[2].lane, 3);
  EXPECT_TRUE(got[1].finish_order.empty());
}

TEST(CycloneBackend, TransientLocalLateJoinerGetsLastSamplePerInstance) {
  Qos q;
  q.durability = Qos::Durability::kTransientLocal;
  q.history = Qos::History::kKeepLast;
  q.depth = 1;
  Participant pw(Config(205));
  auto w = pw.create_writer<RowerSample>("cyc_tl", q);
  for (int k = 0; k < 3; ++k) {
    for (uint8_t seat = 1; seat <= 8; ++seat) w->write(Rower(2, seat, k));
  }
  Participant pr(Config(205));
  auto r = pr.create_reader<RowerSample>("cyc_tl", q);
  ASSERT_TRUE(r->wait_for_samples(8, 5s));
  std::this_thread::sleep_for(200ms);
  const auto got = r->take_all();
  ASSERT_EQ(got.size(), 8u);
  for (const auto& s : got) EXPECT_EQ(s.t, 2.0);

  // A volatile reader of the same topic gets none of the history.
  Qos v = q;
  v.durability = Qos::Durability::kVolatile;
  auto rv = pr.create_reader<RowerSample>("cyc_tl", v);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(rv->status().samples, 0u);
}

TEST(CycloneBackend, DeadlineMissedIsCountedOnBothSides) {
  Qos q;
  q.deadline = 0.05;
  Participant p(Config(206));
  auto r = p.create_reader<RowerSample>("cyc_deadline", q);
  auto w = p.create_writer<RowerSample>("cyc_deadline", q);
  ASSERT_TRUE(w->wait_for_readers(1, 5s));
  for (int i = 0; i < 10; ++i) {
    w->write(Rower(1, 1, i));
    std::this_thread::sleep_for(10ms);
  }
  const uint64_t before = r->status().deadline_missed;
  EXPECT_EQ(before, 0u);
  std::this_thread::sleep_for(400ms);  // about 8 periods of 50 ms without a sample
  EXPECT_GE(r->status().deadline_missed, 4u);
  EXPECT_GE(w->status().deadline_missed, 4u);
}

TEST(CycloneBackend, ManualByTopicLivelinessIsTracked) {
  Qos q;
  q.liveliness = Qos::Liveliness::kManualByTopic;
  q.lease_duration = 0.2;
  Participant pw(Config(207));
  Participant pr(Config(207));
  auto r = pr.create_reader<RowerSample>("cyc_live", q);
  auto w = pw.create_writer<RowerSample>("cyc_live", q);
  ASSERT_TRUE(r->wait_for_writers(1, 5s));
  w->write(Rower(1, 1, 0.0));
  ASSERT_TRUE(r->wait_for_samples(1, 5s));
  for (int i = 0; i < 6; ++i) {  // asserting keeps the writer alive past the lease
    std::this_thread::sleep_for(50ms);
    w->assert_liveliness();
  }
  EXPECT_EQ(r->status().alive_writers, 1);
  std::this_thread::sleep_for(600ms);  // silence: 3 leases
  ReaderStatus st = r->status();
  EXPECT_EQ(st.alive_writers, 0);
  EXPECT_GE(st.liveliness_changes, 2u);
  EXPECT_GE(w->status().liveliness_lost, 1u);
  w->write(Rower(1, 1, 1.0));  // a write makes it alive again
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(r->status().alive_writers, 1);
}

TEST(CycloneBackend, MatchedCountsFollowTheWriter) {
  Participant p(Config(208));
  auto r = p.create_reader<RowerSample>("cyc_match", ReliableKeepAll());
  EXPECT_EQ(r->matched_writers(), 0);
  {
    auto w = p.create_writer<RowerSample>("cyc_match", ReliableKeepAll());
    ASSERT_TRUE(r->wait_for_writers(1, 5s));
    EXPECT_EQ(w->matched_readers(), 1);
    EXPECT_EQ(w->status().matched_readers, 1);
  }
  const auto end = std::chrono::steady_clock::now() + 5s;
  while (r->matched_writers() != 0 && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(r->matched_writers(), 0);
  EXPECT_EQ(r->status().matched_writers, 0);
}

TEST(CycloneBackend, PartitionsSeparateSessions) {
  Participant pa(Config(209, "club-a"));
  Participant pb(Config(209, "club-b"));
  Participant pa2(Config(209, "club-a"));
  auto ra = pa2.create_reader<RowerSample>("cyc_part", ReliableKeepAll());
  auto rb = pb.create_reader<RowerSample>("cyc_part", ReliableKeepAll());
  auto w = pa.create_writer<RowerSample>("cyc_part", ReliableKeepAll());
  ASSERT_TRUE(w->wait_for_readers(1, 5s));
  w->write(Rower(1, 1, 0.0));
  ASSERT_TRUE(ra->wait_for_samples(1, 5s));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(w->matched_readers(), 1);
  EXPECT_EQ(rb->status().samples, 0u);
  EXPECT_EQ(rb->matched_writers(), 0);
}

TEST(CycloneBackend, DisposeReachesNoValidSampleButKeepsReaderAlive) {
  Participant p(Config(210));
  auto r = p.create_reader<RowerSample>("cyc_dispose", ReliableKeepAll());
  auto w = p.create_writer<RowerSample>("cyc_dispose", ReliableKeepAll());
  ASSERT_TRUE(w->wait_for_readers(1, 5s));
  w->write(Rower(1, 4, 0.0));
  w->dispose(Rower(1, 4, 0.0));
  w->write(Rower(1, 5, 1.0));
  ASSERT_TRUE(r->wait_for_samples(2, 5s));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(r->status().samples, 2u);  // the dispose is not delivered as a sample
}

TEST(CycloneBackend, ReaderDestroyedDuringTrafficStopsCallbacks) {
  Participant pw(Config(214));
  Participant pr(Config(214));
  Qos q;  // reliable keep-last 16
  auto w = pw.create_writer<RowerSample>("cyc_churn", q);
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    for (int i = 0; !stop; ++i) {
      w->write(Rower(1, static_cast<uint8_t>(1 + i % 8), i));
      std::this_thread::sleep_for(200us);
    }
  });
  uint64_t delivered = 0;
  for (int round = 0; round < 20; ++round) {
    std::atomic<uint64_t> calls{0};
    {
      auto r = pr.create_reader<RowerSample>(
          "cyc_churn", q, [&](const RowerSample&) { calls.fetch_add(1); });
      r->set_status_callback([&](StatusEvent, int64_t) { calls.fetch_add(1); });
      std::this_thread::sleep_for(20ms);
    }
    const uint64_t at_destroy = calls.load();
    std::this_thread::sleep_for(5ms);
    EXPECT_EQ(calls.load(), at_destroy) << "callback after the reader was destroyed, round " << round;
    delivered += at_destroy;
  }
  stop = true;
  writer.join();
  EXPECT_GT(delivered, 0u);
}

TEST(CycloneBackend, ParticipantDestroyedBeforeItsReaderAndWriterDoesNotCrash) {
  // README asks for readers and writers to go first; the backend still must not crash
  // (their Cyclone entities die with the participant, the reader thread ends).
  auto p = std::make_unique<Participant>(Config(217));
  auto r = p->create_reader<RowerSample>("cyc_order", ReliableKeepAll());
  auto w = p->create_writer<RowerSample>("cyc_order", ReliableKeepAll());
  ASSERT_TRUE(w->wait_for_readers(1, 5s));
  w->write(Rower(1, 1, 0.0));
  ASSERT_TRUE(r->wait_for_samples(1, 5s));
  p.reset();
  EXPECT_THROW(w->write(Rower(1, 1, 1.0)), Error);  // the Cyclone writer is gone
  r.reset();
  w.reset();
  Participant again(Config(217));  // the domain was released and can be created again
  auto r2 = again.create_reader<RowerSample>("cyc_order", ReliableKeepAll());
  EXPECT_EQ(r2->matched_writers(), 0);
}

// --- A second process: the same binary, re-run with a filter and an environment flag
// "<writer vendor>:<domain>" telling ChildWriter what to do.

constexpr const char* kChildEnv = "CREWSIM_CYCLONE_TEST_CHILD";

TEST(CycloneBackend, ChildWriter) {
  const char* role = std::getenv(kChildEnv);
  if (role == nullptr) GTEST_SKIP() << "run by the SecondProcess* tests";
  const std::string r(role);
  ParticipantConfig c = Config(std::stoi(r.substr(r.find(':') + 1)));
  c.vendor = ParseVendor(r.substr(0, r.find(':')));
  Participant p(c);
  auto w = p.create_writer<RowerSample>("cyc_proc", ReliableKeepAll());
  ASSERT_TRUE(w->wait_for_readers(1, 15s));
  std::this_thread::sleep_for(500ms);  // let the reader's side finish discovering us
  for (int i = 0; i < 10000; ++i) w->write(Rower(7, static_cast<uint8_t>(1 + i % 8), i));
  std::this_thread::sleep_for(3s);  // let the reader acknowledge before the writer goes
}

/// Reader of `reader_vendor` here, a 10,000-sample burst from a child process writing
/// with `writer_vendor`; returns the seconds from spawn to the last sample.
void SecondProcessBurst(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  ParticipantConfig c = Config(domain);
  c.vendor = reader_vendor;
  Participant p(c);
  auto r = p.create_reader<RowerSample>("cyc_proc", ReliableKeepAll());
  std::string self = "/proc/self/exe";
  std::string filter = "--gtest_filter=CycloneBackend.ChildWriter";
  char* argv[] = {self.data(), filter.data(), nullptr};
  const std::string role = std::string(VendorName(writer_vendor)) + ":" + std::to_string(domain);
  setenv(kChildEnv, role.c_str(), 1);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, self.c_str(), nullptr, nullptr, argv, environ);
  unsetenv(kChildEnv);
  ASSERT_EQ(spawned, 0);
  const auto t0 = std::chrono::steady_clock::now();
  const bool all = r->wait_for_samples(10000, 40s);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(all) << r->status().samples;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const ReaderStatus st = r->status();
  EXPECT_EQ(st.samples, 10000u);
  EXPECT_EQ(st.lost, 0u);
  ::testing::Test::RecordProperty("spawn_to_last_sample_s", std::to_string(s));
  std::printf("second process %s -> %s: %llu samples, lost %llu, %.3f s from spawn to the last sample\n",
              std::string(VendorName(writer_vendor)).c_str(), std::string(VendorName(reader_vendor)).c_str(),
              static_cast<unsigned long long>(st.samples), static_cast<unsigned long long>(st.lost), s);
}

TEST(CycloneBackend, SecondProcessBurst) {
  SecondProcessBurst(Vendor::kCycloneDds, Vendor::kCycloneDds, 211);
}

#ifdef CREWSIM_HAVE_FASTDDS
TEST(CycloneBackend, SecondProcessFastWriterToCycloneReader) {
  SecondProcessBurst(Vendor::kFastDds, Vendor::kCycloneDds, 215);
}
TEST(CycloneBackend, SecondProcessCycloneWriterToFastReader) {
  SecondProcessBurst(Vendor::kCycloneDds, Vendor::kFastDds, 216);
}
#endif

// --- Against the Fast DDS backend in the same process (both on 127.0.0.1, no multicast).
#ifdef CREWSIM_HAVE_FASTDDS
void CrossVendorBurst(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  ParticipantConfig cr = Config(domain);
  cr.vendor = reader_vendor;
  ParticipantConfig cw = Config(domain);
  cw.vendor = writer_vendor;
  Participant pr(cr);
  auto r = pr.create_reader<RowerSample>("cyc_cross", ReliableKeepAll());
  Participant pw(cw);
  auto w = pw.create_writer<RowerSample>("cyc_cross", ReliableKeepAll());
  ASSERT_TRUE(w->wait_for_readers(1, 10s));
  ASSERT_TRUE(r->wait_for_writers(1, 10s));
  constexpr int kN = 2000;
  for (int i = 0; i < kN; ++i) w->write(Rower(5, static_cast<uint8_t>(1 + i % 8), i));
  ASSERT_TRUE(r->wait_for_samples(kN, 30s)) << r->status().samples;
  EXPECT_EQ(r->status().lost, 0u);
  const auto all = r->take_all();
  ASSERT_FALSE(all.empty());
  // The newest sample (highest sequence number) is the last one written. Not
  // necessarily the last taken: a Cyclone reader hands a large backlog over
  // grouped by instance (seat), so order across seats is not kept.
  const auto newest = std::max_element(all.begin(), all.end(), [](const RowerSample& a, const RowerSample& b) {
    return a.header.seq < b.header.seq;
  });
  RowerSample expected = Rower(5, static_cast<uint8_t>(1 + (kN - 1) % 8), kN - 1);
  expected.header = newest->header;
  EXPECT_EQ(*newest, expected);
}
TEST(CycloneBackend, CycloneToFastDds) { CrossVendorBurst(Vendor::kCycloneDds, Vendor::kFastDds, 212); }
TEST(CycloneBackend, FastDdsToCyclone) { CrossVendorBurst(Vendor::kFastDds, Vendor::kCycloneDds, 213); }
#endif

}  // namespace
}  // namespace crewsim::transport
