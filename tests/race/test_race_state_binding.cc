// The race_state binding (race_state_binding.h) on a fake wall clock, fed by a real
// RaceRuntime's publications: a race service's states are believed, an intruder's
// start signal (published more often) is refused and counted while the service is
// heard; a service restarted with a new publication binds once the old one has been
// silent for rebind_after_s and is then held against the intruder; an intruder heard first
// holds the binding (the limit of "first publication" without DDS Security).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "crewsim/race/race_runtime.h"
#include "crewsim/race/race_state_binding.h"
#include "crewsim/util/check.h"

namespace crewsim::race {
namespace {

constexpr std::int64_t kEpochNs = 1'700'000'000'000'000'000;
constexpr std::uint64_t kService = 0x1111, kRestarted = 0x2222, kIntruder = 0x9999;
constexpr std::int64_t kForgedStartNs = kEpochNs + 1'000'000;  // "the race started 1 ms after launch"

RaceParams Sprint() {
  RaceParams p;
  p.id = "sprint";
  p.distance = 100.0;
  p.lanes = {"blue"};
  p.countdown_s = 30.0;
  return p;
}

// A process's view of race_state: the start signal it believes, through the binding.
struct Watcher {
  RaceStateBinding binding;
  std::int64_t t_start_ns = 0;
  explicit Watcher(RaceStateBindingParams p) : binding(p) {}
  void Hear(std::uint64_t publication, std::int64_t t_start, std::int64_t now) {
    if (binding.Accept(publication, now)) t_start_ns = t_start;
  }
};

// Runs `rt` (publishing as `publication`) and an intruder (every 10 ms, if `intruder`)
// from `from_ns` for `seconds` of wall time, 1 ms steps, all heard by `w`.
std::int64_t RunFor(RaceRuntime& rt, std::int64_t* now, std::vector<std::int64_t>* out, Watcher& w,
                 std::uint64_t publication, bool intruder, double seconds) {
  const std::int64_t end = *now + static_cast<std::int64_t>(seconds * 1e9);
  std::int64_t wake = *now;
  for (; *now < end; *now += 1'000'000) {
    if (*now >= wake) {
      out->clear();
      wake = rt.Tick(*now);
      for (std::int64_t t0 : *out) w.Hear(publication, t0, *now);
    }
    if (intruder && (*now / 1'000'000) % 10 == 0) w.Hear(kIntruder, kForgedStartNs, *now);
  }
  return wake;
}

RaceRuntimePorts Ports(std::vector<std::int64_t>* out) {
  RaceRuntimePorts p;
  p.publish = [out](const RaceStateOut&, std::int64_t t_start_ns) { out->push_back(t_start_ns); };
  p.log = [](const std::string&) {};
  return p;
}

TEST(RaceStateBinding, IntruderRefusedWhileTheServiceIsHeardRestartedServiceRebinds) {
  constexpr double kHz = 10.0;
  RaceStateBindingParams bp;
  bp.rebind_after_s = RaceStateRebindAfterS(kHz, 1.0);
  EXPECT_DOUBLE_EQ(bp.rebind_after_s, 5.3);  // 3 periods of 0.1 s + 5 s
  Watcher w(bp);
  std::vector<std::int64_t> out;
  std::int64_t now = kEpochNs;
  RaceRuntime rt({Sprint()}, kHz, 1.0, Ports(&out));
  rt.Begin(now);
  const std::int64_t t_start = rt.t_start_ns("sprint");
  RunFor(rt, &now, &out, w, kService, true, 5.0);
  EXPECT_EQ(w.binding.bound(), kService);
  EXPECT_EQ(w.t_start_ns, t_start) << "the intruder's start signal was believed";
  EXPECT_GE(w.binding.accepted(), 49u);  // 10 Hz for 5 s
  EXPECT_GE(w.binding.refused(), 499u);  // the intruder at 100 Hz for 5 s (its first sample came after the service's)
  EXPECT_EQ(w.binding.rebinds(), 0u);

  // The service dies; 4 s later a restarted one (a new publication) resumes from its checkpoint.
  const RaceCheckpoint c = rt.Checkpoint("s", now);
  now += 4'000'000'000;
  RaceRuntime again({Sprint()}, kHz, 1.0, Ports(&out));
  again.Resume(c, now);
  const std::uint64_t accepted_before = w.binding.accepted();
  RunFor(again, &now, &out, w, kRestarted, false, 0.15);  // at most 4.2 s of silence: not yet
  EXPECT_EQ(w.binding.bound(), kService);
  EXPECT_EQ(w.binding.accepted(), accepted_before);
  // (An intruder publishing in this gap would bind first: the window DDS Security closes.)
  RunFor(again, &now, &out, w, kRestarted, false, 1.5);
  const std::uint64_t refused_before = w.binding.refused();
  RunFor(again, &now, &out, w, kRestarted, true, 2.0);
  EXPECT_GE(w.binding.refused() - refused_before, 199u);
  EXPECT_EQ(w.binding.bound(), kRestarted) << "a restarted race service must be believed once the old one is silent";
  EXPECT_EQ(w.binding.rebinds(), 1u);
  EXPECT_EQ(w.t_start_ns, t_start);
}

TEST(RaceStateBinding, IntruderHeardFirstHoldsTheBindingWhileItPublishes) {
  Watcher w(RaceStateBindingParams{});
  std::vector<std::int64_t> out;
  std::int64_t now = kEpochNs;
  w.Hear(kIntruder, kForgedStartNs, now);
  RaceRuntime rt({Sprint()}, 10.0, 1.0, Ports(&out));
  rt.Begin(now);
  RunFor(rt, &now, &out, w, kService, true, 2.0);
  EXPECT_EQ(w.binding.bound(), kIntruder);
  EXPECT_EQ(w.t_start_ns, kForgedStartNs);
  EXPECT_GE(w.binding.refused(), 19u);  // every state of the service
}

TEST(RaceStateBinding, NoOriginIsRefusedAndBadParametersThrow) {
  RaceStateBinding b;
  EXPECT_FALSE(b.Accept(0, kEpochNs));
  EXPECT_EQ(b.refused(), 1u);
  EXPECT_EQ(b.bound(), 0u);
  RaceStateBindingParams p;
  p.rebind_after_s = -1.0;
  EXPECT_THROW(RaceStateBinding{p}, Error);
  EXPECT_THROW(RaceStateRebindAfterS(0.0, 1.0), Error);
  EXPECT_THROW(RaceStateRebindAfterS(10.0, 0.0), Error);
}

}  // namespace
}  // namespace crewsim::race
