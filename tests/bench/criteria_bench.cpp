// Cost of the criteria pass of one crash case: CFC 1000 on three head axes, the resultant, peak,
// 3 ms clip, HIC15 and HIC36 of a 5 s channel at 10 kHz. Prints samples per second.
#include <cmath>
#include <numbers>
#include <random>

#include <benchmark/benchmark.h>

#include <crashsweep/criteria/cfc_filter.hpp>
#include <crashsweep/criteria/clip.hpp>
#include <crashsweep/criteria/hic.hpp>
#include <crashsweep/criteria/resultant.hpp>
#include <crashsweep/criteria/units.hpp>

namespace {

namespace cr = crashsweep::criteria;

constexpr double kRate_hz = 10000.0;
constexpr double kRecord_s = 5.0;

// a crash-like head channel: a vehicle impact, a floor impact with a rebound, sensor noise
cr::Channel crash_like_axis(double share, std::uint64_t seed) {
  cr::Channel channel{0.0, kRate_hz,
                      std::vector<double>(static_cast<std::size_t>(kRecord_s * kRate_hz) + 1)};
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> noise(0.0, 0.5);
  struct Pulse {
    double start_s, duration_s, amplitude_g;
  };
  const Pulse pulses[] = {{0.040, 0.012, 300.0}, {1.200, 0.008, 150.0}, {1.260, 0.010, 60.0}};
  for (std::size_t i = 0; i < channel.values.size(); ++i) {
    const double t = channel.time_at(i);
    double a = noise(generator);
    for (const Pulse& p : pulses) {
      if (t >= p.start_s && t <= p.start_s + p.duration_s) {
        a += share * p.amplitude_g * std::sin(std::numbers::pi * (t - p.start_s) / p.duration_s);
      }
    }
    channel.values[i] = cr::from_g(a);
  }
  return channel;
}

void criteria_pass(benchmark::State& state, const cr::Channel& x, const cr::Channel& y,
                   const cr::Channel& z) {
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores)
  for (auto _ : state) {
    const cr::Channel fx = cr::cfc_filter(x, cr::ChannelFrequencyClass::kCfc1000);
    const cr::Channel fy = cr::cfc_filter(y, cr::ChannelFrequencyClass::kCfc1000);
    const cr::Channel fz = cr::cfc_filter(z, cr::ChannelFrequencyClass::kCfc1000);
    const cr::Channel a = cr::resultant(fx, fy, fz);
    benchmark::DoNotOptimize(cr::peak(a));
    benchmark::DoNotOptimize(cr::clip_3ms(a));
    benchmark::DoNotOptimize(cr::hic15(a));
    benchmark::DoNotOptimize(cr::hic36(a));
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(x.values.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void criteria_pass_crash_channel(benchmark::State& state) {
  static const cr::Channel x = crash_like_axis(0.8, 1);
  static const cr::Channel y = crash_like_axis(0.36, 2);
  static const cr::Channel z = crash_like_axis(0.48, 3);
  criteria_pass(state, x, y, z);
}
BENCHMARK(criteria_pass_crash_channel)->Unit(benchmark::kMillisecond);

// the search's worst case: a long plateau, where no start can be skipped
void hic_worst_case_plateau(benchmark::State& state) {
  static const cr::Channel plateau{
      0.0, kRate_hz,
      std::vector<double>(static_cast<std::size_t>(kRecord_s * kRate_hz) + 1, cr::from_g(50.0))};
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores)
  for (auto _ : state) {
    benchmark::DoNotOptimize(cr::hic15(plateau));
    benchmark::DoNotOptimize(cr::hic36(plateau));
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(plateau.values.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(hic_worst_case_plateau)->Unit(benchmark::kMillisecond);

void hic_crash_channel(benchmark::State& state) {
  static const cr::Channel x = crash_like_axis(1.0, 5);
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores)
  for (auto _ : state) {
    benchmark::DoNotOptimize(cr::hic15(x));
    benchmark::DoNotOptimize(cr::hic36(x));
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(x.values.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(hic_crash_channel)->Unit(benchmark::kMillisecond);

void cfc_filter_one_axis(benchmark::State& state) {
  static const cr::Channel x = crash_like_axis(1.0, 4);
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores)
  for (auto _ : state)
    benchmark::DoNotOptimize(cr::cfc_filter(x, cr::ChannelFrequencyClass::kCfc1000));
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(x.values.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(cfc_filter_one_axis)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
