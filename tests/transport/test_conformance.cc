// The backend conformance suite: the same tests against every backend built
// (parameterised over Vendor). Each test has its own domain (DomainFor(test id)).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "crewsim/transport/participant.h"
#include "crewsim/util/check.h"
#include "transport_test_util.h"

namespace crewsim::transport {
namespace {

using namespace std::chrono_literals;
using testing::DomainFor;
using testing::LoopbackConfig;
using testing::MakeSample;
using testing::SameBody;
using testing::WaitUntil;

class Conformance : public ::testing::TestWithParam<Vendor> {
 protected:
  testing::ShmGuard shm_;
};

// Writes `sent` every 10 ms until the reader has it (bounded), then compares.
template <class T>
void RoundTrip(Participant& pub, Participant& sub, int i) {
  SCOPED_TRACE(msg::GetTypeInfo(msg::TopicTraits<T>::kId).name);
  auto r = sub.create_reader<T>();
  auto w = pub.create_writer<T>();
  ASSERT_TRUE(w->wait_for_readers(1, 10s));
  ASSERT_TRUE(r->wait_for_writers(1, 10s));
  const T sent = MakeSample<T>(i);
  std::optional<T> got;
  for (int k = 0; k < 500 && !got; ++k) {
    w->write(sent);
    got = r->wait_for(10ms);
  }
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(SameBody(sent, *got));
  EXPECT_EQ(got->header.writer_id, w->writer_id());
  EXPECT_GE(got->header.seq, 1u);
  EXPECT_GT(got->header.t_source_ns, 0);
  EXPECT_EQ(r->status().lost, 0u);
}

TEST_P(Conformance, PubSubEveryTopicType) {
  const int d = DomainFor(1, GetParam());
  Participant pub(LoopbackConfig(GetParam(), d, "pub"));
  Participant sub(LoopbackConfig(GetParam(), d, "sub"));
  RoundTrip<msg::RowerSample>(pub, sub, 1);
  RoundTrip<msg::BoatState>(pub, sub, 2);
  RoundTrip<msg::SeatLoads>(pub, sub, 3);
  RoundTrip<msg::StrokeMetrics>(pub, sub, 4);
  RoundTrip<msg::RaceControl>(pub, sub, 5);
  RoundTrip<msg::RaceState>(pub, sub, 6);
  RoundTrip<msg::Status>(pub, sub, 7);
  EXPECT_EQ(msg::AllTypeIds().size(), 7u) << "a new topic type needs a RoundTrip line here";
}

// Keys: a durable KEEP_LAST 1 topic keeps one sample per instance, so a late joiner gets
// the last value of each boat, and nothing of the overwritten ones.
TEST_P(Conformance, KeyedInstancesAndDurableLateJoiner) {
  const int d = DomainFor(2, GetParam());
  Participant pub(LoopbackConfig(GetParam(), d, "pub"));
  auto w = pub.create_writer<msg::BoatState>();
  ASSERT_EQ(Participant::TopicQos("boat_state").durability, Qos::Durability::kTransientLocal);
  ASSERT_EQ(Participant::TopicQos("boat_state").depth, 1);
  for (int round = 0; round < 3; ++round) {
    for (uint32_t boat = 1; boat <= 4; ++boat) {
      msg::BoatState s = MakeSample<msg::BoatState>(0);
      s.boat_id = boat;
      s.distance = 100.0 * round + boat;
      w->write(s);
    }
  }
  Participant sub(LoopbackConfig(GetParam(), d, "late"));
  auto r = sub.create_reader<msg::BoatState>();
  ASSERT_TRUE(r->wait_for_samples(4, 10s));
  std::this_thread::sleep_for(300ms);  // anything more would be a bug
  const auto all = r->take_all();
  ASSERT_EQ(all.size(), 4u);
  std::set<uint32_t> boats;
  for (const auto& s : all) {
    boats.insert(s.boat_id);
    EXPECT_EQ(s.distance, 200.0 + s.boat_id) << "late joiner must get the last sample of boat " << s.boat_id;
  }
  EXPECT_EQ(boats.size(), 4u);
}

TEST_P(Conformance, DurableRaceStateForLateJoiner) {
  const int d = DomainFor(3, GetParam());
  Participant pub(LoopbackConfig(GetParam(), d, "referee"));
  auto w = pub.create_writer<msg::RaceState>();
  const msg::RaceState sent = MakeSample<msg::RaceState>(3);
  w->write(sent);
  Participant sub(LoopbackConfig(GetParam(), d, "display"));
  auto r = sub.create_reader<msg::RaceState>();
  auto got = r->wait_for(10s);
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(SameBody(sent, *got));
}

TEST_P(Conformance, DeadlineMissedOnSilentStation) {
  const int d = DomainFor(4, GetParam());
  Participant pub(LoopbackConfig(GetParam(), d, "rig"));
  Participant sub(LoopbackConfig(GetParam(), d, "sim"));
  const Qos& q = Participant::TopicQos("rower_sample");
  ASSERT_GT(q.deadline, 0.0);
  auto r = sub.create_reader<msg::RowerSample>();
  auto w = pub.create_writer<msg::RowerSample>();
  ASSERT_TRUE(w->wait_for_readers(1, 10s));
  for (int k = 0; k < 10; ++k) {
    w->write(MakeSample<msg::RowerSample>(0));
    std::this_thread::sleep_for(std::chrono::duration<double>(q.deadline / 5));
  }
  ASSERT_TRUE(r->wait_for_samples(1, 5s));
  const uint64_t before = r->status().deadline_missed;
  // The station falls silent: the reader must report missed deadlines within a few periods.
  EXPECT_TRUE(WaitUntil([&] { return r->status().deadline_missed > before; }, 10 * q.deadline + 2.0));
}

TEST_P(Conformance, LivelinessLostWhenWriterStopsAsserting) {
  const int d = DomainFor(5, GetParam());
  Participant pub(LoopbackConfig(GetParam(), d, "proc"));
  Participant sub(LoopbackConfig(GetParam(), d, "monitor"));
  Qos q = Participant::TopicQos("status");
  q.liveliness = Qos::Liveliness::kManualByTopic;
  q.lease_duration = 0.4;
  q.deadline = 0.0;
  auto r = sub.create_reader<msg::Status>("status_liveliness", q);
  auto w = pub.create_writer<msg::Status>("status_liveliness", q);
  ASSERT_TRUE(w->wait_for_readers(1, 10s));
  w->write(MakeSample<msg::Status>(0));  // a write asserts liveliness
  ASSERT_TRUE(WaitUntil([&] { return r->status().alive_writers == 1; }, 5.0));
  // Silent for longer than the lease: not alive any more.
  ASSERT_TRUE(WaitUntil([&] { return r->status().alive_writers == 0; }, 5.0));
  EXPECT_GE(r->status().liveliness_changes, 2u);
  w->write(MakeSample<msg::Status>(1));  // alive again
  EXPECT_TRUE(WaitUntil([&] { return r->status().alive_writers == 1; }, 5.0));
}

TEST_P(Conformance, ReliableBurstWithoutLoss) {
  const int d = DomainFor(6, GetParam());
  Participant pub(LoopbackConfig(GetParam(), d, "rig"));
  Participant sub(LoopbackConfig(GetParam(), d, "sim"));
  Qos q = Participant::TopicQos("rower_sample");
  q.history = Qos::History::kKeepAll;
  q.deadline = 0.0;
  std::atomic<uint64_t> count{0};
  auto r = sub.create_reader<msg::RowerSample>(
      "rower_burst", q, [&](const msg::RowerSample&) { ++count; });
  auto w = pub.create_writer<msg::RowerSample>("rower_burst", q);
  ASSERT_TRUE(w->wait_for_readers(1, 10s));
  ASSERT_TRUE(r->wait_for_writers(1, 10s));
  constexpr uint64_t kN = 20000;
  msg::RowerSample s = MakeSample<msg::RowerSample>(0);
  for (uint64_t k = 0; k < kN; ++k) {
    s.seat = static_cast<uint8_t>(1 + k % 8);
    w->write(s);
  }
  ASSERT_TRUE(r->wait_for_samples(kN, 30s)) << "received " << r->status().samples;
  const ReaderStatus st = r->status();
  EXPECT_EQ(st.samples, kN);
  EXPECT_EQ(st.lost, 0u);
  EXPECT_EQ(st.duplicates, 0u);
  EXPECT_EQ(count.load(), kN);
}

// A writer that is about to go (a process's last heartbeat, the final race state)
// waits until its reliable readers have everything. Here the reader is in this
// process, which both vendors serve in the writer's own thread, so only the way
// through is checked; a stuck reader in another process, where the wait must time
// out, is E2eStatus.* (tests/e2e/test_status.cc).
TEST_P(Conformance, WaitForAcknowledgments) {
  const int d = DomainFor(10, GetParam());
  Participant pub(LoopbackConfig(GetParam(), d, "rig"));
  Participant sub(LoopbackConfig(GetParam(), d, "console"));
  Qos q = Participant::TopicQos("rower_sample");
  q.history = Qos::History::kKeepAll;
  q.deadline = 0.0;
  std::atomic<uint64_t> count{0};
  auto r = sub.create_reader<msg::RowerSample>("rower_acks", q, [&](const msg::RowerSample&) { ++count; });
  auto w = pub.create_writer<msg::RowerSample>("rower_acks", q);
  ASSERT_TRUE(w->wait_for_readers(1, 10s));
  ASSERT_TRUE(r->wait_for_writers(1, 10s));
  EXPECT_TRUE(w->wait_for_acknowledgments(1s));  // nothing written yet: nothing to wait for
  constexpr uint64_t kN = 2000;
  const msg::RowerSample s = MakeSample<msg::RowerSample>(0);
  for (uint64_t k = 0; k < kN; ++k) w->write(s);
  EXPECT_TRUE(w->wait_for_acknowledgments(20s));
  EXPECT_TRUE(WaitUntil([&] { return count.load() == kN; }, 5.0)) << count.load() << " of " << kN;
}

// Loss is visible: the reader counts sequence gaps per writer (the writer skips numbers
// as if samples had been lost on the wire), and per-writer counting keeps two writers apart.
TEST_P(Conformance, SequenceGapsDetected) {
  const int d = DomainFor(7, GetParam());
  Participant pub(LoopbackConfig(GetParam(), d, "rig"));
  Participant sub(LoopbackConfig(GetParam(), d, "sim"));
  Qos q = Participant::TopicQos("rower_sample");
  q.deadline = 0.0;
  auto r = sub.create_reader<msg::RowerSample>("rower_gaps", q);
  auto w1 = pub.create_writer<msg::RowerSample>("rower_gaps", q);
  auto w2 = pub.create_writer<msg::RowerSample>("rower_gaps", q);
  ASSERT_TRUE(w1->wait_for_readers(1, 10s));
  ASSERT_TRUE(w2->wait_for_readers(1, 10s));
  ASSERT_TRUE(r->wait_for_writers(2, 10s));
  const msg::RowerSample s = MakeSample<msg::RowerSample>(0);
  for (int k = 0; k < 10; ++k) w1->write(s);  // 1..10
  w1->skip_sequence_numbers_for_test(5);      // 11..15 "lost"
  for (int k = 0; k < 10; ++k) w1->write(s);  // 16..25
  for (int k = 0; k < 20; ++k) w2->write(s);  // 1..20, no loss
  ASSERT_TRUE(r->wait_for_samples(40, 10s)) << r->status().samples;
  const ReaderStatus st = r->status();
  EXPECT_EQ(st.samples, 40u);
  EXPECT_EQ(st.lost, 5u);
  EXPECT_EQ(st.writers_seen, 2u);
  EXPECT_EQ(st.duplicates, 0u);
}

TEST_P(Conformance, UnsupportedDurabilityThrows) {
  const int d = DomainFor(8, GetParam());
  Participant p(LoopbackConfig(GetParam(), d));
  Qos q = Participant::TopicQos("race_state");
  q.durability = Qos::Durability::kTransient;
  EXPECT_THROW(p.create_writer<msg::RaceState>("race_state", q), Error);
  q.durability = Qos::Durability::kPersistent;
  EXPECT_THROW(p.create_reader<msg::RaceState>("race_state", q), Error);
}

TEST_P(Conformance, PartitionsIsolate) {
  const int d = DomainFor(9, GetParam());
  ParticipantConfig a = LoopbackConfig(GetParam(), d, "a");
  a.partition = "race-1";
  ParticipantConfig b = a;
  b.partition = "race-2";
  Participant pa(a), pa2(a), pb(b);
  auto w = pa.create_writer<msg::Status>();
  auto same = pa2.create_reader<msg::Status>();
  auto other = pb.create_reader<msg::Status>();
  ASSERT_TRUE(same->wait_for_writers(1, 10s));
  w->write(MakeSample<msg::Status>(0));
  ASSERT_TRUE(same->wait_for_samples(1, 5s));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(other->status().samples, 0u);
  EXPECT_EQ(other->matched_writers(), 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, Conformance, ::testing::ValuesIn(testing::BuiltVendors()),
                         testing::VendorParamName);

}  // namespace
}  // namespace crewsim::transport
