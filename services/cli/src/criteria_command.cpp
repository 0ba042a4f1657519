#include "criteria_command.hpp"

#include <ostream>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/channels/channel_csv.hpp>
#include <crashsweep/criteria/cfc_filter.hpp>
#include <crashsweep/criteria/clip.hpp>
#include <crashsweep/criteria/colour_band.hpp>
#include <crashsweep/criteria/head.hpp>
#include <crashsweep/criteria/hic.hpp>
#include <crashsweep/criteria/resultant.hpp>
#include <crashsweep/criteria/units.hpp>

#include "exit_code.hpp"

namespace crashsweep::cli {
namespace {

namespace cr = crashsweep::criteria;

// a record shorter than the HIC15 window cannot be told from a truncated one
constexpr double kMinimumRecord_s = 0.015;

nlohmann::ordered_json hic_json(const cr::HicResult& result) {
  return {{"value", result.value}, {"t1", result.t1_s}, {"t2", result.t2_s}};
}

std::string table_text(const nlohmann::ordered_json& result) {
  const auto hic_row = [](const nlohmann::ordered_json& value) {
    return fmt::format("{:.1f}  (t1 {:.4f} s, t2 {:.4f} s)", value["value"].get<double>(),
                       value["t1"].get<double>(), value["t2"].get<double>());
  };
  std::string text;
  const auto row = [&text](const char* key, const std::string& value) {
    text += fmt::format("{:<28}{}\n", key, value);
  };
  row("file", result["file"].get<std::string>());
  row("samples", fmt::format("{}", result["samples"].get<std::size_t>()));
  row("sample rate", fmt::format("{:.1f} Hz", result["sample_rate_hz"].get<double>()));
  row("filter", result["cfc"].is_string() ? std::string("none")
                                          : fmt::format("CFC {}", result["cfc"].get<int>()));
  row("peak", fmt::format("{:.1f} g at {:.4f} s ({})", result["peak_g"].get<double>(),
                          result["peak_time_s"].get<double>(),
                          result["bands"]["peak_g"].get<std::string>()));
  row("3 ms clip (cumulative)", fmt::format("{:.1f} g", result["a3ms_g"].get<double>()));
  row("3 ms clip (continuous)", fmt::format("{:.1f} g", result["a3ms_continuous_g"].get<double>()));
  row("HIC15", hic_row(result["hic15"]) + " " + result["bands"]["hic15"].get<std::string>());
  row("HIC36", hic_row(result["hic36"]));
  row("skull fracture risk", fmt::format("{:.1f} % (from HIC15, AIS >= 2)",
                                         100.0 * result["skull_fracture_risk"].get<double>()));
  return text;
}

}  // namespace

nlohmann::ordered_json channel_criteria(const CriteriaOptions& options) {
  const channels::ChannelFileRules rules{{{"a"}, {"ax", "ay", "az"}}, 0.01, kMinimumRecord_s};
  channels::ChannelTable table = channels::read_channel_csv(options.file, rules);

  // the unit of the file to SI
  if (options.units != "g" && options.units != "m/s2") {
    throw std::invalid_argument(
        fmt::format("unknown unit '{}' (expected g or m/s2)", options.units));
  }
  if (options.units == "g") {
    for (auto& channel : table.channels) {
      for (double& value : channel.values) value = cr::from_g(value);
    }
  }

  // J211: filter each axis, then form the resultant
  const bool filtered = options.cfc != "none";
  if (filtered) {
    const cr::ChannelFrequencyClass cfc = cr::parse_channel_frequency_class(options.cfc);
    for (auto& channel : table.channels) {
      try {
        channel = cr::cfc_filter(channel, cfc);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(fmt::format("{}: {}", options.file.string(), error.what()));
      }
    }
  }
  const cr::Channel acceleration =
      table.names.size() == 1
          ? table.channels.front()
          : cr::resultant(table.column("ax"), table.column("ay"), table.column("az"));

  const cr::Peak peak = cr::peak(acceleration);
  const cr::HicResult hic15 = cr::hic15(acceleration);
  const cr::HicResult hic36 = cr::hic36(acceleration);

  nlohmann::ordered_json result;
  result["file"] = options.file.string();
  result["samples"] = acceleration.values.size();
  result["sample_rate_hz"] = acceleration.sample_rate_hz;
  result["duration_s"] = acceleration.duration_s();
  result["units"] = options.units;
  if (filtered) {
    result["cfc"] = std::stoi(options.cfc);
  } else {
    result["cfc"] = "none";
  }
  result["resultant_of"] = table.names;
  result["peak_g"] = cr::to_g(peak.value);
  result["peak_time_s"] = peak.time_s;
  result["a3ms_g"] = cr::to_g(cr::clip_3ms(acceleration));
  result["a3ms_continuous_g"] = cr::to_g(cr::clip_continuous(acceleration, 0.003));
  result["hic15"] = hic_json(hic15);
  result["hic36"] = hic_json(hic36);
  result["skull_fracture_risk"] = cr::skull_fracture_probability(hic15.value);
  result["skull_fracture_risk_hic36"] = cr::skull_fracture_probability(hic36.value);
  result["bands"] = {{"hic15", cr::to_string(cr::hic_band(hic15.value))},
                     {"peak_g", cr::to_string(cr::peak_g_band(cr::to_g(peak.value)))}};
  return result;
}

int run_criteria(const CriteriaOptions& options, std::ostream& out, std::ostream& err) {
  nlohmann::ordered_json result;
  try {
    result = channel_criteria(options);
  } catch (const channels::ChannelFileError& error) {
    err << "crashsweep criteria: " << error.what() << '\n';
    return kExitInvalidInput;
  } catch (const std::invalid_argument& error) {
    err << "crashsweep criteria: " << error.what() << '\n';
    return kExitInvalidInput;
  }
  if (options.format == "json") {
    out << result.dump(2) << '\n';
  } else {
    out << table_text(result);
  }
  return kExitOk;
}

}  // namespace crashsweep::cli
