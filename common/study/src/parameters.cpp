#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/study/fnv1a.hpp>
#include <crashsweep/study/parameters.hpp>

namespace crashsweep::study {
namespace {

using Kind = ParameterSpec::Kind;

ParameterSpec number(const char* name, std::optional<double> value, double min, double max,
                     const char* description) {
  ParameterSpec spec;
  spec.name = name;
  spec.kind = Kind::kNumber;
  if (value) spec.default_value = *value;
  spec.min = min;
  spec.max = max;
  spec.description = description;
  return spec;
}

ParameterSpec flag(const char* name, bool value, const char* description) {
  ParameterSpec spec;
  spec.name = name;
  spec.kind = Kind::kFlag;
  spec.default_value = value;
  spec.description = description;
  return spec;
}

ParameterSpec named(const char* name, const char* value, std::vector<std::string> names,
                    const char* description) {
  ParameterSpec spec;
  spec.name = name;
  spec.kind = Kind::kName;
  spec.default_value = std::string(value);
  spec.names = std::move(names);
  spec.description = description;
  return spec;
}

// the dampings every body case may override (thesis Table 6-6 values are the model's own)
void add_dampings(std::vector<ParameterSpec>& specs) {
  specs.push_back(number("joint_damping", std::nullopt, 0.0, 50.0,
                         "every joint's damping, N m s/rad (model: 0.2, Table 6-6)"));
  specs.push_back(number("contact_damping", std::nullopt, 0.0, 20000.0,
                         "head and flesh against the vehicle, N s/m"));
  specs.push_back(number("thorax_contact_damping", std::nullopt, 0.0, 20000.0,
                         "thorax against the vehicle, N s/m"));
}

}  // namespace

const std::vector<std::string>& scenarios() {
  static const std::vector<std::string> names{"ptw-frontal", "pedestrian", "head-drop",
                                              "helmet-drop", "ride"};
  return names;
}

const std::vector<ParameterSpec>& parameters_of(const std::string& scenario) {
  static const std::map<std::string, std::vector<ParameterSpec>> specs = [] {
    std::map<std::string, std::vector<ParameterSpec>> all;
    // vehicles are files of the model data: any name here, the worker checks it exists
    auto& ptw = all["ptw-frontal"];
    ptw.push_back(number("ptw_kph", 50.0, 0.0, 150.0, "motorcycle speed, km/h"));
    ptw.push_back(number("vehicle_kph", 30.0, 0.0, 150.0, "opposing vehicle speed, km/h"));
    ptw.push_back(named("vehicle", "van", {}, "vehicle file (van, estate, none)"));
    ptw.push_back(flag("helmet", true, "full-face helmet"));
    ptw.push_back(number("vehicle_braking_g", 0.8, 0.0, 1.5, "vehicle braking from contact, g"));
    ptw.push_back(number("ptw_braking_g", 0.0, 0.0, 1.2, "motorcycle braking, g"));
    ptw.push_back(number("offset_m", 0.0, -1.5, 1.5, "vehicle moved to its right, m"));
    ptw.push_back(number("duration_s", 5.0, 1e-3, 10.0, "time limit, s"));
    ptw.push_back(number("step_s", 1e-4, 1e-5, 1e-4, "ODE step and sensor interval, s"));
    add_dampings(ptw);
    auto& pedestrian = all["pedestrian"];
    pedestrian.push_back(number("vehicle_kph", 40.0, 0.0, 150.0, "vehicle speed, km/h"));
    pedestrian.push_back(named("vehicle", "van", {}, "vehicle file (van, estate)"));
    pedestrian.push_back(
        number("vehicle_braking_g", 0.8, 0.0, 1.5, "vehicle braking from contact, g"));
    pedestrian.push_back(number("duration_s", 5.0, 1e-3, 10.0, "time limit, s"));
    pedestrian.push_back(number("step_s", 1e-4, 1e-5, 1e-4, "ODE step and sensor interval, s"));
    add_dampings(pedestrian);
    for (const char* drop : {"head-drop", "helmet-drop"}) {
      auto& specs_of_drop = all[drop];
      specs_of_drop.push_back(number("impact_speed_mps",
                                     std::string(drop) == "head-drop" ? 2.716 : 7.5, 1e-3, 15.0,
                                     "speed at contact, m/s"));
      specs_of_drop.push_back(named("orientation", "frontal",
                                    {"frontal", "lateral", "occipital", "crown"},
                                    "side of the head that meets the anvil"));
      specs_of_drop.push_back(number("duration_s", 0.04, 0.005, 1.0, "simulated time, s"));
      specs_of_drop.push_back(number("step_s", 1e-4, 1e-6, 1e-4, "ODE step, s"));
    }
    auto& ride = all["ride"];
    ride.push_back(number("duration_s", 20.0, 1e-3, 600.0, "simulated time, s"));
    ride.push_back(named("method", "adams", {"adams", "bdf"}, "CVODE method"));
    return all;
  }();
  const auto found = specs.find(scenario);
  if (found == specs.end())
    throw std::invalid_argument(fmt::format(
        "unknown scenario '{}' (expected ptw-frontal, pedestrian, head-drop, helmet-drop or ride)",
        scenario));
  return found->second;
}

std::string canonical_text(const ParameterValue& value) {
  if (const auto* number_value = std::get_if<double>(&value))
    return fmt::format("{:.17g}", *number_value);
  if (const auto* flag_value = std::get_if<bool>(&value)) return *flag_value ? "true" : "false";
  return std::get<std::string>(value);
}

CaseKey case_key(const std::string& scenario, const std::string& model_version,
                 const CaseParameters& parameters) {
  CaseKey key;
  key.text = "scenario=" + scenario + ";model=" + model_version;
  for (const auto& [name, value] : parameters) key.text += ";" + name + "=" + canonical_text(value);
  Fnv1a hash;
  hash.add(key.text);
  key.hash = fmt::format("{:016x}", hash.value());
  return key;
}

}  // namespace crashsweep::study
