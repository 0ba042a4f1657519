#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <crashsweep/criteria/lower_extremity.hpp>

namespace crashsweep::criteria {
namespace {

// thesis 4.5.7
constexpr double kFemurLimitAtZero_n = 9070.0;
constexpr double kFemurLimitLong_n = 7580.0;
constexpr double kFemurLimitKnee_s = 0.010;
constexpr double kTibiaMomentCritical_nm = 225.0;
constexpr double kTibiaForceCritical_n = 35900.0;

}  // namespace

double femur_force_limit_n(double duration_s) {
  if (duration_s >= kFemurLimitKnee_s) return kFemurLimitLong_n;
  return kFemurLimitAtZero_n -
         (kFemurLimitAtZero_n - kFemurLimitLong_n) * std::max(0.0, duration_s) / kFemurLimitKnee_s;
}

FemurForceResult femur_force_criterion(const Channel& axial_compression_n) {
  require_valid(axial_compression_n, 1, "femur force");
  std::vector<double> compression;
  for (const double force : axial_compression_n.values) {
    if (force > 0.0) compression.push_back(force);
  }
  FemurForceResult result;
  if (compression.empty()) return result;
  std::sort(compression.begin(), compression.end(), std::greater<>());
  result.peak_compression_n = compression.front();
  const double interval_s = axial_compression_n.interval_s();
  // the k-th largest sample stands for a level held k intervals in all; the limit never drops
  // under 7.58 kN, so once F / 7.58 kN cannot win the scan can stop
  for (std::size_t k = 0; k < compression.size(); ++k) {
    const double level = compression[k];
    if (level / kFemurLimitLong_n <= result.limit_ratio) break;
    const double duration = static_cast<double>(k + 1) * interval_s;
    const double ratio = level / femur_force_limit_n(duration);
    if (ratio > result.limit_ratio) {
      result.limit_ratio = ratio;
      result.critical_duration_s = duration;
    }
  }
  return result;
}

Peak tibia_index(const Channel& bending_moment_nm, const Channel& axial_compression_n) {
  require_valid(bending_moment_nm, 1, "tibia bending moment");
  require_valid(axial_compression_n, 1, "tibia axial force");
  require_same_sampling(bending_moment_nm, axial_compression_n, "tibia index");
  Peak best{0.0, bending_moment_nm.start_time_s};
  for (std::size_t i = 0; i < bending_moment_nm.values.size(); ++i) {
    const double value = std::abs(bending_moment_nm.values[i]) / kTibiaMomentCritical_nm +
                         std::max(0.0, axial_compression_n.values[i]) / kTibiaForceCritical_n;
    if (value > best.value) best = Peak{value, bending_moment_nm.time_at(i)};
  }
  return best;
}

}  // namespace crashsweep::criteria
