#include "simulate_command.hpp"

#include <cmath>
#include <ctime>
#include <fstream>
#include <ostream>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/channels/channel_csv.hpp>
#include <crashsweep/criteria/cfc_filter.hpp>
#include <crashsweep/criteria/head.hpp>
#include <crashsweep/criteria/head_channel.hpp>
#include <crashsweep/criteria/resultant.hpp>
#include <crashsweep/sim/contact_table.hpp>
#include <crashsweep/sim/crash_case.hpp>
#include <crashsweep/sim/head_drop.hpp>
#include <crashsweep/sim/model_files.hpp>
#include <crashsweep/sim/ode_world.hpp>

#include "cpu_clock.hpp"
#include "crash_json.hpp"
#include "criteria_json.hpp"
#include "exit_code.hpp"

namespace crashsweep::cli {
namespace {

namespace cr = crashsweep::criteria;

sim::HeadDropCase drop_case(const SimulateOptions& options) {
  sim::HeadDropCase drop;
  drop.helmet = options.scenario == "helmet-drop";
  if (options.drop_height_m && options.impact_speed_mps) {
    throw std::invalid_argument("give --drop-height-m or --impact-speed-mps, not both");
  }
  if (options.drop_height_m) {
    if (!(*options.drop_height_m > 0.0 && *options.drop_height_m <= 5.0)) {
      throw std::invalid_argument(
          fmt::format("--drop-height-m {} is outside (0, 5] m", *options.drop_height_m));
    }
    drop.impact_speed_mps = std::sqrt(2.0 * sim::kGravity_mps2 * *options.drop_height_m);
  } else if (options.impact_speed_mps) {
    drop.impact_speed_mps = *options.impact_speed_mps;
  } else {
    // the references' own conditions: 376 mm (49 CFR 572.32), 7.5 m/s (ECE R22.05)
    drop.impact_speed_mps = drop.helmet ? 7.5 : std::sqrt(2.0 * sim::kGravity_mps2 * 0.376);
  }
  drop.side = sim::parse_impact_side(options.orientation);
  drop.step_s = options.step_s;
  drop.duration_s = options.duration_s.value_or(0.040);
  sim::require_valid(drop);
  return drop;
}

std::string table_text(const nlohmann::ordered_json& r) {
  std::string text;
  const auto row = [&text](const char* key, const std::string& value) {
    text += fmt::format("{:<26}{}\n", key, value);
  };
  row("scenario", r["scenario"].get<std::string>());
  row("status",
      r["status"].get<std::string>() + (r["message"].get<std::string>().empty()
                                            ? ""
                                            : " (" + r["message"].get<std::string>() + ")"));
  row("impact speed", fmt::format("{:.3f} m/s ({})", r["impact_speed_mps"].get<double>(),
                                  r["orientation"].get<std::string>()));
  if (r["status"] == "ok") {
    row("peak", fmt::format("{:.1f} g at {:.4f} s", r["peak_g"].get<double>(),
                            r["peak_time_s"].get<double>()));
    row("3 ms clip", fmt::format("{:.1f} g", r["a3ms_g"].get<double>()));
    row("HIC15", fmt::format("{:.1f}", r["hic15"]["value"].get<double>()));
    row("HIC36", fmt::format("{:.1f}", r["hic36"]["value"].get<double>()));
    row("rebound speed", fmt::format("{:.3f} m/s", r["rebound_speed_mps"].get<double>()));
    row("max penetration", fmt::format("{:.2f} mm", 1000.0 * r["max_penetration_m"].get<double>()));
    row("contact duration",
        fmt::format("{:.2f} ms", 1000.0 * r["contact_duration_s"].get<double>()));
  }
  row("simulated / cpu",
      fmt::format("{:.3f} s / {:.4f} s", r["simulated_s"].get<double>(), r["cpu_s"].get<double>()));
  return text;
}

sim::CrashCase crash_case(const SimulateOptions& options) {
  sim::CrashCase crash;
  crash.scenario = sim::parse_crash_scenario(options.scenario);
  if (crash.scenario == sim::CrashScenario::kPedestrian) {
    // thesis 6.1: an unprotected pedestrian, hit by a van
    crash.ptw_kph = 0.0;
    crash.helmet = false;
    crash.vehicle_kph = 40.0;
  }
  if (options.ptw_kph) crash.ptw_kph = *options.ptw_kph;
  if (options.vehicle_kph) crash.vehicle_kph = *options.vehicle_kph;
  if (options.vehicle) crash.vehicle = *options.vehicle;
  if (options.helmet) crash.helmet = *options.helmet == "on";
  if (options.vehicle_braking_g) crash.vehicle_braking_g = *options.vehicle_braking_g;
  if (options.ptw_braking_g) crash.ptw_braking_g = *options.ptw_braking_g;
  if (options.offset_m) crash.offset_m = *options.offset_m;
  if (options.duration_s) crash.duration_s = *options.duration_s;
  crash.step_s = options.step_s;
  crash.joint_damping_nms_per_rad = options.joint_damping;
  crash.contact_damping_nspm = options.contact_damping;
  crash.thorax_contact_damping_nspm = options.thorax_contact_damping;
  sim::require_valid(crash);
  return crash;
}

void write_crash_channels(const std::filesystem::path& dir, const sim::CrashResult& run) {
  std::filesystem::create_directories(dir);
  const auto& sensors = run.sensors;
  // acceleration apart, so `crashsweep criteria head_acceleration.csv` reads it back
  channels::write_channel_csv(dir / "head_acceleration.csv", {"ax", "ay", "az"},
                              sensors.select({"head_ax", "head_ay", "head_az"}));
  channels::write_channel_csv(dir / "head_rotation.csv",
                              {"wx", "wy", "wz", "alphax", "alphay", "alphaz"},
                              sensors.select({"head_wx", "head_wy", "head_wz", "head_alphax",
                                              "head_alphay", "head_alphaz"}));
  std::vector<std::string> rest;
  for (const auto& name : sensors.names) {
    if (!name.starts_with("head_")) rest.push_back(name);
  }
  channels::write_channel_csv(dir / "body.csv", rest, sensors.select(rest));
  std::ofstream log(dir / "contacts.csv");
  log << "start_s,end_s,a,b,peak_force_n\n";
  for (const auto& event : run.contacts) {
    log << fmt::format("{:.4f},{:.4f},{},{},{:.1f}\n", event.start_s, event.end_s, event.a, event.b,
                       event.peak_force_n);
  }
  if (!log) throw std::runtime_error("cannot write " + (dir / "contacts.csv").string());
}

nlohmann::ordered_json simulate_crash(const SimulateOptions& options, sim::CrashCase& crash) {
  crash = crash_case(options);
  const sim::BodyModel& body = sim::body_model_file();
  const sim::ContactTable& contacts = sim::contact_laws_file();
  const sim::PtwModel& ptw = sim::sport_ptw_file();
  const double cpu_start = thread_cpu_s();
  const sim::CrashResult run = sim::run_crash(crash, body, contacts, ptw);
  nlohmann::ordered_json result = crash_case_json(crash);
  result.update(crash_result_json(run));
  result["cpu_s"] = thread_cpu_s() - cpu_start;
  if (!options.channels_dir.empty() && !run.sensors.channels.front().values.empty())
    write_crash_channels(options.channels_dir, run);
  return result;
}

bool is_crash(const std::string& scenario) {
  return scenario == "ptw-frontal" || scenario == "pedestrian";
}

}  // namespace

nlohmann::ordered_json simulate(const SimulateOptions& options) {
  if (is_crash(options.scenario)) {
    sim::CrashCase crash;
    return simulate_crash(options, crash);
  }
  if (options.scenario != "head-drop" && options.scenario != "helmet-drop") {
    throw std::invalid_argument(fmt::format("unknown scenario '{}'", options.scenario));
  }
  const sim::HeadDropCase drop = drop_case(options);
  const sim::ContactTable& contacts = sim::contact_laws_file();

  const double cpu_start = thread_cpu_s();
  const sim::HeadDropResult run = sim::run_head_drop(drop, contacts);

  nlohmann::ordered_json result;
  result["scenario"] = options.scenario;
  result["status"] = run.status;
  result["message"] = run.message;
  result["orientation"] = options.orientation;
  result["impact_speed_mps"] = run.impact_speed_mps;
  result["step_s"] = drop.step_s;
  if (run.status == "ok") {
    // head CFC 1000 per axis, then the resultant (thesis and J211)
    const cr::Channel linear =
        cr::filtered_resultant(run.sensors.channel("ax"), run.sensors.channel("ay"),
                               run.sensors.channel("az"), cr::ChannelFrequencyClass::kCfc1000);
    const cr::Channel alpha =
        cr::resultant(run.sensors.channel("alphax"), run.sensors.channel("alphay"),
                      run.sensors.channel("alphaz"));
    add_head_criteria(result, cr::head_channel_criteria(linear));
    result["peak_angular_acceleration_radps2"] = cr::peak(alpha).value;
    result["gambit"] = cr::gambit(linear, alpha).value;
  } else {
    result["peak_g"] = nullptr;
    result["a3ms_g"] = nullptr;
    result["hic15"] = nullptr;
    result["hic36"] = nullptr;
  }
  result["rebound_speed_mps"] = run.rebound_speed_mps;
  result["max_penetration_m"] = run.max_penetration_m;
  result["contact_duration_s"] = run.contact_duration_s;
  result["simulated_s"] = run.simulated_s;
  result["cpu_s"] = thread_cpu_s() - cpu_start;

  if (!options.channels_dir.empty() && !run.sensors.channels.front().values.empty()) {
    std::filesystem::create_directories(options.channels_dir);
    // acceleration apart, so `crashsweep criteria head_acceleration.csv` reads it back
    channels::write_channel_csv(
        options.channels_dir / "head_acceleration.csv", {"ax", "ay", "az"},
        {run.sensors.channel("ax"), run.sensors.channel("ay"), run.sensors.channel("az")});
    channels::write_channel_csv(options.channels_dir / "head_rotation.csv",
                                {"wx", "wy", "wz", "alphax", "alphay", "alphaz"},
                                {run.sensors.channel("wx"), run.sensors.channel("wy"),
                                 run.sensors.channel("wz"), run.sensors.channel("alphax"),
                                 run.sensors.channel("alphay"), run.sensors.channel("alphaz")});
  }
  return result;
}

int run_simulate(const SimulateOptions& options, std::ostream& out, std::ostream& err) {
  nlohmann::ordered_json result;
  sim::CrashCase crash;
  try {
    result = is_crash(options.scenario) ? simulate_crash(options, crash) : simulate(options);
  } catch (const std::invalid_argument& error) {
    err << "crashsweep simulate: " << error.what() << '\n';
    return kExitInvalidInput;
  } catch (const sim::DataFileError& error) {
    err << "crashsweep simulate: " << error.what() << '\n';
    return kExitInvalidInput;
  } catch (const std::exception& error) {
    // a model that cannot be built (overlapping parts, a missing law) is the build's fault
    err << "crashsweep simulate: the case could not run: " << error.what() << '\n';
    return kExitCasesFailed;
  }
  if (options.format == "json") {
    out << result.dump(2) << '\n';
  } else {
    out << (is_crash(options.scenario) ? crash_table_text(crash, result) : table_text(result));
  }
  return result["status"] == "ok" ? kExitOk : kExitCasesFailed;
}

}  // namespace crashsweep::cli
