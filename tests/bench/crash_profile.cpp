// Where a crash case's CPU time goes, by phase, over the nine cases of thesis Table 7-1 (the
// rider on the sport motorcycle into the van, helmet on, vehicle braking 0.8 g): the set-up (the
// scene built, the rider settled on the motorcycle), the approach until the first contact with
// the vehicle, the main impact (its 150 ms window), the flight to the head's first touch of the
// road, the floor impacts (to the end of the last head touch), the sliding to rest after it, and
// the report (channels filtered, criteria). The run itself times each step (sim::StepTimes: the
// steady clock, which is CPU time on an otherwise idle core); the table sums the nine cases. A
// figure, never asserted on: run it on a quiet machine.
//   crashsweep_crash_profile [--quick]   (--quick: the first case only)
#include <algorithm>
#include <array>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <crashsweep/sim/crash_case.hpp>

namespace {

namespace sim = crashsweep::sim;

enum Phase { kSetup, kApproach, kMain, kFlight, kFloor, kSlide, kReport, kPhases };
constexpr std::array<const char*, kPhases> kNames{"set-up (scene, settling)",
                                                  "approach to first contact",
                                                  "main impact (150 ms)",
                                                  "flight to the road",
                                                  "floor impacts",
                                                  "sliding to rest",
                                                  "report (filters, criteria)"};

struct PhaseTotal {
  double cpu_s = 0.0;
  double simulated_s = 0.0;
  std::size_t steps = 0;
  std::size_t fine_steps = 0;
};

// the phase a step ending at `end_s` belongs to
Phase phase_of(double end_s, const sim::CrashResult& result) {
  if (!result.first_vehicle_contact_s || end_s <= *result.first_vehicle_contact_s) return kApproach;
  if (result.main_impact && end_s <= result.main_impact->end_s) return kMain;
  if (!result.floor_contact_s || end_s <= *result.floor_contact_s) return kFlight;
  if (!result.floor_impacts.empty() && end_s <= result.floor_impacts.back().end_s) return kFloor;
  return kSlide;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const auto dir = sim::model_data_dir();
  const sim::BodyModel body = sim::BodyModel::load(dir / "body_50th_male.toml");
  const sim::ContactTable laws = sim::ContactTable::load(dir / "contact_laws.toml");
  const sim::PtwModel ptw = sim::PtwModel::load(dir / "ptw_sport.toml");
  // jobs/thesis-table-7-1.toml's pairs
  const std::vector<std::pair<double, double>> pairs{
      {48, 0}, {70, 0}, {70, 50}, {30, 50}, {30, 30}, {50, 30}, {70, 30}, {30, 70}, {50, 70}};
  std::array<PhaseTotal, kPhases> totals{};
  std::vector<double> case_cpu_s;
  for (const auto& [ptw_kph, vehicle_kph] : pairs) {
    sim::CrashCase crash;
    crash.ptw_kph = ptw_kph;
    crash.vehicle_kph = vehicle_kph;
    sim::StepTimes times;
    const sim::CrashResult result =
        sim::run_crash(crash, body, laws, ptw, sim::scene_constants_file(), nullptr, &times);
    double case_s = times.setup_cpu_s + times.report_cpu_s;
    totals[kSetup].cpu_s += times.setup_cpu_s;
    totals[kReport].cpu_s += times.report_cpu_s;
    double previous_end_s = 0.0;
    for (std::size_t i = 0; i < times.step_wall_s.size(); ++i) {
      PhaseTotal& total = totals[phase_of(times.step_end_s[i], result)];
      total.cpu_s += times.step_wall_s[i];
      total.simulated_s += times.step_end_s[i] - previous_end_s;
      ++total.steps;
      if (times.step_fine[i]) ++total.fine_steps;
      previous_end_s = times.step_end_s[i];
      case_s += times.step_wall_s[i];
    }
    case_cpu_s.push_back(case_s);
    std::cout << fmt::format(
        "ptw {:>2.0f} km/h, van {:>2.0f} km/h: {:.3f} s CPU, {:.2f} s simulated, "
        "{} steps ({} fine), main HIC15 {:.0f}\n",
        ptw_kph, vehicle_kph, case_s, result.simulated_s, result.steps, result.fine_steps,
        result.main_impact ? result.main_impact->head.hic15.value : 0.0);
    if (quick) break;
  }
  double all_s = 0.0;
  for (const auto& total : totals) all_s += total.cpu_s;
  std::cout << fmt::format(
      "\n| phase | CPU s ({} cases) | share | simulated s | steps | fine | us/step |\n",
      case_cpu_s.size());
  std::cout << "|---|---:|---:|---:|---:|---:|---:|\n";
  for (int p = 0; p < kPhases; ++p) {
    const PhaseTotal& total = totals[static_cast<std::size_t>(p)];
    const std::string per_step =
        total.steps > 0
            ? fmt::format("{:.1f}", 1e6 * total.cpu_s / static_cast<double>(total.steps))
            : std::string("-");
    std::cout << fmt::format("| {} | {:.3f} | {:.0f} % | {:.2f} | {} | {} | {} |\n",
                             kNames[static_cast<std::size_t>(p)], total.cpu_s,
                             100.0 * total.cpu_s / all_s, total.simulated_s, total.steps,
                             total.fine_steps, per_step);
  }
  std::sort(case_cpu_s.begin(), case_cpu_s.end());
  std::cout << fmt::format("\nmedian CPU per case {:.3f} s (min {:.3f}, max {:.3f})\n",
                           case_cpu_s[case_cpu_s.size() / 2], case_cpu_s.front(),
                           case_cpu_s.back());
  return 0;
}
