// Cost of the whole body on ODE: the 15-segment dummy falling face down onto the road from
// 0.5 m for 1 s at the 0.1 ms step (contacts, joint resistance, sensors, all of it). Prints the
// cost per step and the real-time factor (simulated seconds per second of CPU).
#include <benchmark/benchmark.h>

#include <crashsweep/sim/body_fall.hpp>

namespace {

namespace sim = crashsweep::sim;

void body_fall(benchmark::State& state, bool helmet) {
  const sim::BodyModel model = sim::BodyModel::load(sim::model_data_dir() / "body_50th_male.toml");
  const sim::ContactTable laws =
      sim::ContactTable::load(sim::model_data_dir() / "contact_laws.toml");
  sim::BodyFallCase fall;
  fall.helmet = helmet;
  std::size_t steps = 0;
  double simulated_s = 0.0;
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores)
  for (auto _ : state) {
    const sim::BodyFallResult result = sim::run_body_fall(fall, model, laws);
    benchmark::DoNotOptimize(result.final_energy_j);
    steps = result.steps;
    simulated_s = result.simulated_s;
  }
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["realtime_factor"] =
      benchmark::Counter(simulated_s, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(body_fall, bare_head, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(body_fall, helmet, true)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
