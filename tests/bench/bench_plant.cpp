// Plant speed: one RK4 step of the full 6-DOF model (uniform and sheared current), the
// plant's share of a paper mission (3100 ticks of 10 steps), and 300 s of open-loop time
// (3000 samples of 10 steps each, with the manoeuvre runner around it).
// Targets: <= 0.4 us per step, <= 12 ms of plant per paper mission (a Monte Carlo campaign
// of 50 missions per second on 2 cores, the node included), on the 2-core dev machine.
#include <benchmark/benchmark.h>

#include <numbers>

#include "host_sim/maneuver/maneuver.hpp"
#include "host_sim/plant/plant.hpp"

namespace {

using namespace auv::sim;

void BM_Rk4Step(benchmark::State& state) {
  Plant plant(PlantConfig{});
  PlantState s;
  s.eta(2) = 20.0;
  s.nu << 1.8, 0.1, 0.05, 0.01, 0.02, 0.05;
  plant.reset(s);
  ActuatorCommand cmd{0.1, 0.05, 1432.0, 1432.0};
  const Vec3 current(0.0, 0.25, 0.0);
  for (auto _ : state) {
    plant.step(cmd, current);
    benchmark::DoNotOptimize(plant.state());
  }
}
BENCHMARK(BM_Rk4Step);

void BM_Rk4StepShearedCurrent(benchmark::State& state) {
  Plant plant(PlantConfig{});
  PlantState s;
  s.eta(2) = 20.0;
  s.nu << 1.8, 0.1, 0.05, 0.01, 0.02, 0.05;
  plant.reset(s);
  ActuatorCommand cmd{0.1, 0.05, 1432.0, 1432.0};
  CurrentConfig c;
  c.speed_mps = 0.25;
  c.direction_rad = std::numbers::pi / 2.0;
  c.shear_mps_per_m = -0.005;
  c.veer_rad_per_m = 0.01;
  const OceanCurrent current(c);
  for (auto _ : state) {
    plant.step(cmd, current);
    benchmark::DoNotOptimize(plant.state());
  }
}
BENCHMARK(BM_Rk4StepShearedCurrent);

// The plant's work in one paper mission: 3100 ticks x 10 RK4 steps in a turn, with current.
void BM_PaperMissionPlant(benchmark::State& state) {
  CurrentConfig c;
  c.speed_mps = 0.25;
  c.direction_rad = std::numbers::pi / 2.0;
  const ActuatorCommand cmd{-0.17, 0.005, 1605.0, 1605.0};
  for (auto _ : state) {
    Plant plant(PlantConfig{});
    PlantState s;
    s.eta << 0.0, 35.0, 0.5, 0.0, 0.0, std::numbers::pi / 2.0;
    plant.reset(s);
    OceanCurrent current(c);
    for (int tick = 0; tick < 3100; ++tick) {
      plant.advance(cmd, current, 10);
    }
    benchmark::DoNotOptimize(plant.state());
  }
}
BENCHMARK(BM_PaperMissionPlant)->Unit(benchmark::kMillisecond);

void BM_OpenLoop300s(benchmark::State& state) {
  ManeuverSpec spec;
  spec.rpm = 1432.4;
  spec.rudder_deg = 15.0;
  spec.stern_deg = -2.0;
  spec.from_s = 30.0;
  spec.duration_s = 300.0;
  spec.current.speed_mps = 0.25;
  spec.current.direction_rad = std::numbers::pi / 2.0;
  for (auto _ : state) {
    double sink = 0.0;
    const ManeuverResult r =
        run_maneuver(spec, [&](const PlantState& st, bool) { sink += st.eta(0); });
    benchmark::DoNotOptimize(sink);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_OpenLoop300s)->Unit(benchmark::kMillisecond);

}  // namespace
