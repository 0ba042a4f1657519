#include "case_runner.hpp"

#include <exception>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <crashsweep/datafile/toml_fields.hpp>

#include "cpu_clock.hpp"
#include "ride_command.hpp"
#include "simulate_command.hpp"

namespace crashsweep::worker {
namespace {

double number(const study::CaseParameters& parameters, const char* name) {
  const auto found = parameters.find(name);
  if (found == parameters.end()) throw std::invalid_argument(fmt::format("no parameter {}", name));
  return std::get<double>(found->second);
}

std::optional<double> optional_number(const study::CaseParameters& parameters, const char* name) {
  const auto found = parameters.find(name);
  if (found == parameters.end()) return std::nullopt;
  return std::get<double>(found->second);
}

std::string name_of(const study::CaseParameters& parameters, const char* name) {
  const auto found = parameters.find(name);
  if (found == parameters.end()) throw std::invalid_argument(fmt::format("no parameter {}", name));
  return std::get<std::string>(found->second);
}

// a job's case parameters are `crashsweep simulate`'s options under their job-file names
cli::SimulateOptions simulate_options(const std::string& scenario,
                                      const study::CaseParameters& parameters) {
  cli::SimulateOptions options;
  options.scenario = scenario;
  options.format = "json";
  options.step_s = number(parameters, "step_s");
  options.duration_s = number(parameters, "duration_s");
  if (scenario == "head-drop" || scenario == "helmet-drop") {
    options.impact_speed_mps = number(parameters, "impact_speed_mps");
    options.orientation = name_of(parameters, "orientation");
    return options;
  }
  if (scenario == "ptw-frontal") {
    options.ptw_kph = number(parameters, "ptw_kph");
    options.helmet = std::get<bool>(parameters.at("helmet")) ? "on" : "off";
    options.ptw_braking_g = number(parameters, "ptw_braking_g");
    options.offset_m = number(parameters, "offset_m");
  }
  options.vehicle_kph = number(parameters, "vehicle_kph");
  options.vehicle = name_of(parameters, "vehicle");
  options.vehicle_braking_g = number(parameters, "vehicle_braking_g");
  options.joint_damping = optional_number(parameters, "joint_damping");
  options.contact_damping = optional_number(parameters, "contact_damping");
  options.thorax_contact_damping = optional_number(parameters, "thorax_contact_damping");
  return options;
}

void add_metric(CaseRun& run, const char* name, const nlohmann::ordered_json& value) {
  if (value.is_number()) run.metrics.emplace_back(name, value.get<double>());
}

// an impact's criteria: {hic15: {value}, hic36: {value}, peak_g} (null if it did not happen)
void add_impact(CaseRun& run, const nlohmann::ordered_json& impact, const char* suffix) {
  if (!impact.is_object()) return;
  if (impact.contains("hic15") && impact["hic15"].is_object())
    add_metric(run, fmt::format("hic15_{}", suffix).c_str(), impact["hic15"]["value"]);
  if (impact.contains("hic36") && impact["hic36"].is_object())
    add_metric(run, fmt::format("hic36_{}", suffix).c_str(), impact["hic36"]["value"]);
  if (impact.contains("peak_g"))
    add_metric(run, fmt::format("peak_g_{}", suffix).c_str(), impact["peak_g"]);
}

void run_scenario(const std::string& scenario, const study::CaseParameters& parameters,
                  CaseRun& run) {
  nlohmann::ordered_json result;
  if (scenario == "ride") {
    cli::RideOptions options;
    options.duration_s = number(parameters, "duration_s");
    options.method = name_of(parameters, "method");
    result = cli::ride(options);
    result.erase("settings");
  } else {
    result = cli::simulate(simulate_options(scenario, parameters));
    if (scenario == "ptw-frontal" || scenario == "pedestrian") {
      add_impact(run, result["main_impact"], "main");
      add_impact(run, result["floor_impact"], "floor");
      add_metric(run, "thac", result["thac"]);
      add_metric(run, "throw_distance_m", result["throw_distance_m"]);
    } else {
      add_impact(run, result, "main");
    }
  }
  run.status = result["status"].get<std::string>();
  run.message = result["message"].get<std::string>();
  if (result["simulated_s"].is_number()) run.simulated_s = result["simulated_s"].get<double>();
  run.result_json = result.dump();
}

}  // namespace

CaseRun run_case(const std::string& scenario, const study::CaseParameters& parameters) {
  CaseRun run;
  const double cpu_start = cli::thread_cpu_s();
  try {
    run_scenario(scenario, parameters, run);
  } catch (const std::invalid_argument& error) {
    run = CaseRun{};
    run.status = "invalid";
    run.message = error.what();
  } catch (const std::bad_variant_access& error) {
    run = CaseRun{};
    run.status = "invalid";
    run.message = fmt::format("a parameter has the wrong type: {}", error.what());
  } catch (const datafile::DataFileError& error) {
    run = CaseRun{};
    run.status = "invalid";
    run.message = error.what();
  } catch (const std::exception& error) {
    // a model that cannot be built, a file that cannot be read: the case fails, the worker goes on
    run = CaseRun{};
    run.status = "failed";
    run.message = error.what();
  }
  run.cpu_s = cli::thread_cpu_s() - cpu_start;
  return run;
}

}  // namespace crashsweep::worker
