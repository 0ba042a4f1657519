// Cost of one crash case of thesis Table 7-1: the rider on the sport motorcycle at 50 km/h into
// the van at 30 km/h, helmet on, to rest or 5 s. Prints the CPU time per case, the real-time
// factor and the cost per ODE step (median over repetitions with deploy/bench.sh).
#include <benchmark/benchmark.h>

#include <crashsweep/sim/crash_case.hpp>

namespace {

namespace sim = crashsweep::sim;

void table_7_1_case(benchmark::State& state, double ptw_kph, double vehicle_kph) {
  const auto dir = sim::model_data_dir();
  const sim::BodyModel body = sim::BodyModel::load(dir / "body_50th_male.toml");
  const sim::ContactTable laws = sim::ContactTable::load(dir / "contact_laws.toml");
  const sim::PtwModel ptw = sim::PtwModel::load(dir / "ptw_sport.toml");
  sim::CrashCase crash;
  crash.ptw_kph = ptw_kph;
  crash.vehicle_kph = vehicle_kph;
  std::size_t steps = 0;
  double simulated_s = 0.0;
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores)
  for (auto _ : state) {
    const sim::CrashResult result = sim::run_crash(crash, body, laws, ptw);
    benchmark::DoNotOptimize(result.throw_distance_m);
    steps = result.steps;
    simulated_s = result.simulated_s;
  }
  state.counters["simulated_s"] = simulated_s;
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["realtime_factor"] =
      benchmark::Counter(simulated_s, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(table_7_1_case, ptw50_van30, 50.0, 30.0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(table_7_1_case, ptw70_van50, 70.0, 50.0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
