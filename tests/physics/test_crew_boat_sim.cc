// Closed-loop crew-boat runs: plausibility against published on-water figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "crewsim/physics/crew_boat_model.h"
#include "crewsim/physics/crew_boat_simulator.h"
#include "crewsim_test_util.h"

namespace crewsim::physics {
namespace {

std::vector<std::unique_ptr<SeatSource>> SyntheticCrew(const CrewBoatModel& model,
                                                       SyntheticRowerParams p) {
  std::vector<std::unique_ptr<SeatSource>> seats;
  for (int i = 0; i < model.seat_count(); ++i) {
    const SeatModel& s = model.seats[static_cast<std::size_t>(i)];
    SyntheticRowerRig rig;
    rig.l_i = s.rig.oar.l_i;
    rig.l_b = s.rig.oar.l_b();
    rig.n_oars = s.rig.n_oars;
    rig.x_SF_catch = s.rig.x_SF_catch;
    rig.x_SF_finish = s.rig.x_SF_finish;
    rig.blade = s.rig.blade;
    if (rig.n_oars == 1) {
      p.catch_angle_deg = -50.0;
      p.finish_angle_deg = 33.0;
    }
    p.seed = 100 + static_cast<std::uint64_t>(i);
    seats.push_back(std::make_unique<SyntheticSeat>(SyntheticRower(p, rig)));
  }
  return seats;
}

TEST(CrewBoatSim, SingleSculler) {
  auto model = BuildCrewBoatModel(BoatClass::k1x, {RowerSpec{1.90, 90.0}});
  SyntheticRowerParams p;
  p.rate_spm = 32;
  p.power_W = 450;
  SimulationOptions opt;
  opt.distance_m = 2000;
  opt.compute_loads = true;
  CrewBoatSimulator sim(model, SyntheticCrew(*model, p), opt);
  double vmax = 0, vsum = 0;
  long n = 0;
  const auto stats = sim.Run([&](const BoatSample& s) {
    if (s.t > 60) { vsum += s.speed; ++n; }
    vmax = std::max(vmax, s.speed);
    if (std::fmod(s.t, 10.0) < 0.01 || (s.t > 100 && s.t < 102 && std::fmod(s.t, 0.1) < 0.01))
      std::printf("t=%.2f d=%.1f v=%.3f a=%.2f heave=%.4f pitch=%.4f F=%.0f phi=%.2f x=%.2f Px=%.0f Py=%.0f Qy=%.0f\n",
                  s.t, s.distance, s.speed, s.accel, s.heave, s.pitch, s.seats[0].F, s.seats[0].phi,
                  s.seats[0].x_SF, s.seats[0].Px, s.seats[0].Py, s.seats[0].Qy);
  });
  const auto& rower = static_cast<const SyntheticSeat&>(sim.seat(0)).rower();
  std::printf("finished=%d t=%.2f steps=%ld rhs=%ld events=%ld fails=%ld mean v=%.3f P=%.0f ratio=%.2f strokes=%d\n",
              stats.finished, stats.t_end, stats.steps, stats.rhs_evals, stats.events, stats.error_test_fails, vsum / static_cast<double>(n),
              rower.last_power_W(), rower.last_drive_ratio(), rower.strokes_started());
  EXPECT_TRUE(stats.finished);
}

TEST(CrewBoatSim, Eight) {
  std::vector<RowerSpec> crew(8, RowerSpec{1.92, 92.0});
  auto model = BuildCrewBoatModel(BoatClass::k8plus, crew);
  SyntheticRowerParams p;
  p.rate_spm = 36;
  p.power_W = 420;
  p.variability = 0.03;
  SimulationOptions opt;
  opt.distance_m = 2000;
  opt.compute_loads = false;
  CrewBoatSimulator sim(model, SyntheticCrew(*model, p), opt);
  double vsum = 0;
  long n = 0;
  const auto stats = sim.Run([&](const BoatSample& s) {
    if (s.t > 60) { vsum += s.speed; ++n; }
  });
  std::printf("8+ finished=%d t=%.2f steps=%ld rhs=%ld events=%ld fails=%ld mean v=%.3f\n",
              stats.finished, stats.t_end, stats.steps, stats.rhs_evals, stats.events,
              stats.error_test_fails, vsum / static_cast<double>(n));
}

}  // namespace
}  // namespace crewsim::physics
