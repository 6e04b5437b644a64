// Physics benchmarks (Google Benchmark). Run:
//   build/release/tests/bench/bench_physics --benchmark_min_time=1
// Figures and the command line are recorded in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include "crewsim/physics/crew_boat_simulator.h"
#include "crewsim/physics/crew_dynamics.h"
#include "crewsim/sim/crew_builder.h"

namespace crewsim::physics {
namespace {

const BoatClass kClasses[] = {BoatClass::k1x, BoatClass::k2x, BoatClass::k4x, BoatClass::k2minus,
                              BoatClass::k4minus, BoatClass::k4plus, BoatClass::k8plus};

sim::CrewInputs Crew(BoatClass boat) {
  config::CrewConfig crew = config::DefaultCrew(boat);
  config::SyntheticOverrides flags;
  flags.rate_spm = 34.0;
  flags.power_W = 400.0;
  return sim::BuildCrewInputs(crew, flags);
}

// One evaluation of the coupled equations: every seat's kinematics and the
// 3x3 solve (what ARKODE calls per stage).
void BM_RightHandSide(benchmark::State& state) {
  const BoatClass boat = kClasses[state.range(0)];
  sim::CrewInputs in = Crew(boat);
  std::vector<SeatKinematics> kin(in.seats.size());
  HullState hull{10.0, in.model->y_H_rest, 0.003, 5.0, 0.01, 0.01};
  const double y[2] = {-0.5, 0.0};
  CrewDynamicsResult out;
  for (auto _ : state) {
    for (std::size_t i = 0; i < in.seats.size(); ++i) in.seats[i]->Evaluate(0.3, y, hull.v(), &kin[i]);
    ComputeCrewDynamics(*in.model, hull, kin.data(), &out);
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(std::string(BoatClassName(boat)));
}
BENCHMARK(BM_RightHandSide)->DenseRange(0, 6)->Unit(benchmark::kNanosecond);

// A whole race, summary sampling (100 Hz, no loads), model built outside.
void BM_Race2000m(benchmark::State& state) {
  const BoatClass boat = kClasses[state.range(0)];
  double t_end = 0.0;
  long steps = 0, rhs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::CrewInputs in = Crew(boat);
    SimulationOptions opt;
    opt.distance_m = 2000.0;
    opt.compute_loads = false;
    CrewBoatSimulator sim(in.model, std::move(in.seats), opt);
    state.ResumeTiming();
    const SimulationStats s = sim.Run({});
    t_end = s.t_end;
    steps = s.steps;
    rhs = s.rhs_evals;
  }
  state.counters["race_s"] = t_end;
  state.counters["x_realtime"] = benchmark::Counter(t_end * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["rhs"] = static_cast<double>(rhs);
  state.SetLabel(std::string(BoatClassName(boat)));
}
BENCHMARK(BM_Race2000m)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

// Per integration step, with loads at 1 kHz (the CSV path): a 10 s piece.
void BM_Piece10sWithLoads1kHz(benchmark::State& state) {
  const BoatClass boat = kClasses[state.range(0)];
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::CrewInputs in = Crew(boat);
    SimulationOptions opt;
    opt.distance_m = 0.0;
    opt.max_time_s = 10.0;
    opt.output_interval_s = 0.001;
    opt.compute_loads = true;
    CrewBoatSimulator sim(in.model, std::move(in.seats), opt);
    state.ResumeTiming();
    steps = sim.Run({}).steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.SetLabel(std::string(BoatClassName(boat)));
}
BENCHMARK(BM_Piece10sWithLoads1kHz)->Arg(0)->Arg(6)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace crewsim::physics

BENCHMARK_MAIN();
