#include "criteria_json.hpp"

namespace crashsweep::cli {
namespace {

nlohmann::ordered_json hic_json(const criteria::HicResult& result) {
  return {{"value", result.value}, {"t1", result.t1_s}, {"t2", result.t2_s}};
}

}  // namespace

void add_head_criteria(nlohmann::ordered_json& json, const criteria::HeadChannelCriteria& head) {
  json["peak_g"] = head.peak_g;
  json["peak_time_s"] = head.peak_time_s;
  json["a3ms_g"] = head.a3ms_g;
  json["a3ms_continuous_g"] = head.a3ms_continuous_g;
  json["hic15"] = hic_json(head.hic15);
  json["hic36"] = hic_json(head.hic36);
  json["skull_fracture_risk"] = head.skull_fracture_risk;
  json["skull_fracture_risk_hic36"] = head.skull_fracture_risk_hic36;
  json["bands"] = {{"hic15", criteria::to_string(head.hic15_band)},
                   {"peak_g", criteria::to_string(head.peak_g_band)}};
}

}  // namespace crashsweep::cli
