// The paper's force path (rig samples: measured angles, seat, handle force)
// reproduces the closed-loop synthetic boat when fed that boat's own seat
// signals: the same crew rowed once with synthetic rowers and once from the
// rig files they produce (written and read back through the rig CSV format)
// finishes within a small tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "crewsim/config/rig_file.h"
#include "crewsim/physics/crew_boat_simulator.h"
#include "crewsim/sim/crew_builder.h"
#include "crewsim_test_util.h"

namespace crewsim::physics {
namespace {

TEST(ForcePath, RigFilesOfASyntheticCrewRowTheSameRace) {
  config::CrewConfig crew = config::DefaultCrew(BoatClass::k2x);
  crew.seats[0].height_m = 1.80;
  crew.seats[0].mass_kg = 78.0;
  crew.seats[1].synthetic.start_delay_s = 0.02;
  config::SyntheticOverrides flags;
  flags.rate_spm = 30.0;
  flags.power_W = 320.0;

  // 1. Closed loop, recording each seat's signals at 100 Hz.
  sim::CrewInputs in = sim::BuildCrewInputs(crew, flags);
  SimulationOptions opt;
  opt.distance_m = 300.0;
  opt.output_interval_s = 0.01;  // 100 Hz rig samples
  opt.compute_loads = false;
  std::vector<std::vector<RigSample>> rigs(2);
  CrewBoatSimulator closed(in.model, std::move(in.seats), opt);
  const auto closed_stats = closed.Run([&](const BoatSample& s) {
    for (std::size_t i = 0; i < 2; ++i) {
      RigSample r;
      r.t = s.t;
      r.x_SF = s.seats[i].x_SF;
      r.theta = s.seats[i].theta;
      r.phi = {s.seats[i].phi, s.seats[i].phi};
      r.alpha = {s.seats[i].alpha, s.seats[i].alpha};
      r.F = {0.5 * s.seats[i].F, 0.5 * s.seats[i].F};  // summed handle force: half per scull
      if (rigs[i].empty() || r.t > rigs[i].back().t + 1e-9) rigs[i].push_back(r);
    }
  });
  ASSERT_TRUE(closed_stats.finished);

  // 2. The same crew from rig files.
  const auto dir = std::filesystem::temp_directory_path() / ("crewsim_force_path_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string path = (dir / ("seat" + std::to_string(i + 1) + ".csv")).string();
    config::WriteRigFile(path, rigs[i], 2);
    crew.seats[i].source = config::SeatSourceKind::kRig;
    crew.seats[i].rig_file = path;
  }
  sim::CrewInputs rig_in = sim::BuildCrewInputs(crew, flags);
  EXPECT_EQ(rig_in.seat_kind[0], "rig");
  CrewBoatSimulator forced(rig_in.model, std::move(rig_in.seats), opt);
  const auto forced_stats = forced.Run({});
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(forced_stats.finished);
  // Interpolating the samples (C2 B-spline for kinematics and force) is all
  // that differs. Measured at 100 Hz: 0.013 % (an interpolating Catmull-Rom
  // with a linear force gave 0.54 %).
  EXPECT_TRUE(test::RelNear(forced_stats.t_end, closed_stats.t_end, 2e-3))
      << "closed " << closed_stats.t_end << " s, forced " << forced_stats.t_end << " s";
}

}  // namespace
}  // namespace crewsim::physics
