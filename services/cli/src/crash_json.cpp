#include "crash_json.hpp"

#include <fmt/format.h>

#include "criteria_json.hpp"

namespace crashsweep::cli {
namespace {

nlohmann::ordered_json phase_json(const std::optional<sim::ImpactPhase>& phase) {
  if (!phase) return nullptr;
  nlohmann::ordered_json json;
  json["start_s"] = phase->start_s;
  json["end_s"] = phase->end_s;
  add_head_criteria(json, phase->head);
  return json;
}

template <typename T>
nlohmann::ordered_json optional_json(const std::optional<T>& value) {
  if (!value) return nullptr;
  return *value;
}

std::string cell(const nlohmann::ordered_json& phase, const char* key, const char* subkey) {
  if (phase.is_null()) return "-";
  const auto& value = subkey != nullptr ? phase[key][subkey] : phase[key];
  return fmt::format("{:.0f}", value.get<double>());
}

}  // namespace

nlohmann::ordered_json crash_case_json(const sim::CrashCase& crash) {
  nlohmann::ordered_json json;
  json["scenario"] = sim::to_string(crash.scenario);
  json["ptw_kph"] = crash.ptw_kph;
  json["vehicle_kph"] = crash.vehicle_kph;
  json["vehicle"] = crash.vehicle;
  json["helmet"] = crash.helmet ? "on" : "off";
  json["vehicle_braking_g"] = crash.vehicle_braking_g;
  json["ptw_braking_g"] = crash.ptw_braking_g;
  json["offset_m"] = crash.offset_m;
  json["duration_s"] = crash.duration_s;
  json["step_s"] = crash.step_s;
  json["joint_damping"] = optional_json(crash.joint_damping_nms_per_rad);
  json["contact_damping"] = optional_json(crash.contact_damping_nspm);
  json["thorax_contact_damping"] = optional_json(crash.thorax_contact_damping_nspm);
  return json;
}

nlohmann::ordered_json crash_result_json(const sim::CrashResult& result) {
  nlohmann::ordered_json json;
  json["status"] = result.status;
  json["message"] = result.message;
  json["main_impact"] = phase_json(result.main_impact);
  json["floor_impact"] = phase_json(result.floor_impact);
  json["thac"] = result.thac.value;
  json["chest_a3ms_g"] = result.chest_a3ms_g;
  nlohmann::ordered_json neck;
  neck["tension_n"] = result.upper_neck.tension_n;
  neck["compression_n"] = result.upper_neck.compression_n;
  neck["shear_n"] = result.upper_neck.shear_ap_n;
  neck["flexion_moment_nm"] = result.upper_neck.flexion_moment_nm;
  neck["extension_moment_nm"] = result.upper_neck.extension_moment_nm;
  nlohmann::ordered_json reached = nlohmann::ordered_json::array();
  for (const auto& check : result.upper_neck_checks) {
    if (check.reached) reached.push_back(std::string(check.tolerance->criterion));
  }
  neck["table_4_14_reached"] = reached;
  json["upper_neck"] = neck;
  json["femur_left_compression_n"] = result.femur_left.peak_compression_n;
  json["femur_right_compression_n"] = result.femur_right.peak_compression_n;
  json["femur_limit_ratio"] =
      std::max(result.femur_left.limit_ratio, result.femur_right.limit_ratio);
  json["head_peak_angular_acceleration_radps2"] = result.head_peak_angular_acceleration_radps2;
  json["head_gambit"] = result.head_gambit;
  json["first_vehicle_contact_s"] = optional_json(result.first_vehicle_contact_s);
  json["floor_contact_s"] = optional_json(result.floor_contact_s);
  json["first_road_contact"] = result.first_road_contact.empty()
                                   ? nlohmann::ordered_json(nullptr)
                                   : nlohmann::ordered_json(result.first_road_contact);
  json["head_rest_position_m"] = {result.head_rest_position_m.x(), result.head_rest_position_m.y(),
                                  result.head_rest_position_m.z()};
  json["throw_distance_m"] = result.throw_distance_m;
  json["grip_release_left_s"] = optional_json(result.grip_release_left_s);
  json["grip_release_right_s"] = optional_json(result.grip_release_right_s);
  json["came_to_rest"] = result.came_to_rest;
  json["max_penetration_m"] = result.max_penetration_m;
  json["simulated_s"] = result.simulated_s;
  json["steps"] = result.steps;
  return json;
}

std::string crash_table_text(const sim::CrashCase& crash, const nlohmann::ordered_json& r) {
  std::string text;
  const auto& main = r["main_impact"];
  const auto& floor = r["floor_impact"];
  const std::string speeds = crash.scenario == sim::CrashScenario::kPtwFrontal
                                 ? fmt::format("{:.0f}-{:.0f}", crash.ptw_kph, crash.vehicle_kph)
                                 : fmt::format("pedestrian-{:.0f}", crash.vehicle_kph);
  text += fmt::format("{:<28}{:<28}{}\n", "Velocity (kph) PTW-vehicle",
                      "Main impact (with vehicle)", "Secondary impact (with floor)");
  text += fmt::format("{:<28}{:<14}{:<14}{:<14}{}\n", "", "HIC15", "max(g)", "HIC15", "max(g)");
  text += fmt::format(
      "{:<28}{:<14}{:<14}{:<14}{}\n",
      fmt::format("{} {}, helmet {}", speeds, crash.vehicle, crash.helmet ? "on" : "off"),
      cell(main, "hic15", "value"), cell(main, "peak_g", nullptr), cell(floor, "hic15", "value"),
      cell(floor, "peak_g", nullptr));
  text += "\n";
  const auto row = [&text](const char* key, const std::string& value) {
    text += fmt::format("{:<26}{}\n", key, value);
  };
  row("status",
      r["status"].get<std::string>() + (r["message"].get<std::string>().empty()
                                            ? ""
                                            : " (" + r["message"].get<std::string>() + ")"));
  if (!main.is_null()) {
    row("main impact",
        fmt::format("from {:.4f} s: HIC36 {:.0f}, 3 ms {:.0f} g", main["start_s"].get<double>(),
                    main["hic36"]["value"].get<double>(), main["a3ms_g"].get<double>()));
  }
  if (!floor.is_null()) {
    row("floor impact",
        fmt::format("from {:.4f} s: HIC36 {:.0f}, 3 ms {:.0f} g", floor["start_s"].get<double>(),
                    floor["hic36"]["value"].get<double>(), floor["a3ms_g"].get<double>()));
  }
  row("ThAC / chest 3 ms",
      fmt::format("{:.0f} / {:.0f} g", r["thac"].get<double>(), r["chest_a3ms_g"].get<double>()));
  row("upper neck",
      fmt::format(
          "tension {:.0f} N, compression {:.0f} N, flexion {:.0f} N m, extension {:.0f} N m",
          r["upper_neck"]["tension_n"].get<double>(),
          r["upper_neck"]["compression_n"].get<double>(),
          r["upper_neck"]["flexion_moment_nm"].get<double>(),
          r["upper_neck"]["extension_moment_nm"].get<double>()));
  row("femur compression",
      fmt::format("{:.0f} / {:.0f} N (left / right)", r["femur_left_compression_n"].get<double>(),
                  r["femur_right_compression_n"].get<double>()));
  row("head rotation", fmt::format("{:.0f} rad/s², GAMBIT {:.2f}",
                                   r["head_peak_angular_acceleration_radps2"].get<double>(),
                                   r["head_gambit"].get<double>()));
  row("first on the road",
      r["first_road_contact"].is_null() ? "-" : r["first_road_contact"].get<std::string>());
  row("throw distance", fmt::format("{:.2f} m", r["throw_distance_m"].get<double>()));
  row("simulated / cpu",
      fmt::format("{:.3f} s / {:.3f} s{}", r["simulated_s"].get<double>(), r["cpu_s"].get<double>(),
                  r["came_to_rest"].get<bool>() ? " (came to rest)" : ""));
  return text;
}

}  // namespace crashsweep::cli
