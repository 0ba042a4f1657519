// Cost of the planar ride model: the 20 s manoeuvre of thesis A1.4.1 on CVODE (Adams, rel 1e-4,
// abs 1e-6, max step 2 ms). The thesis's MATLAB needed 6.9 s per simulated second (138 s); the
// goal is 1000 times faster, the 20 s in under 0.14 s. Prints the CPU time and the ratio.
#include <benchmark/benchmark.h>

#include <crashsweep/planar/ride_simulation.hpp>

namespace {

namespace planar = crashsweep::planar;

void thesis_manoeuvre(benchmark::State& state, planar::RideSettings::Method method) {
  const planar::RideModel model =
      planar::RideModel::load(planar::ride_data_dir() / "ride_model.toml");
  const planar::Manoeuvre manoeuvre = planar::Manoeuvre::thesis_a1();
  planar::RideSettings settings;
  settings.method = method;
  long steps = 0;
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores)
  for (auto _ : state) {
    const planar::RideResult result = planar::run_ride(model, manoeuvre, settings);
    benchmark::DoNotOptimize(result.max_constraint_drift_m);
    steps = result.statistics.steps;
  }
  state.counters["cvode_steps"] = static_cast<double>(steps);
  // MATLAB's 6.9 s per simulated second, over this run's seconds per simulated second
  state.counters["faster_than_thesis"] =
      benchmark::Counter(6.9 * manoeuvre.duration_s, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(thesis_manoeuvre, adams, planar::RideSettings::Method::kAdams)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(thesis_manoeuvre, bdf, planar::RideSettings::Method::kBdf)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
