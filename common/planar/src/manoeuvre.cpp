#include <algorithm>

#include <crashsweep/datafile/toml_fields.hpp>
#include <crashsweep/planar/manoeuvre.hpp>

namespace crashsweep::planar {

Manoeuvre Manoeuvre::thesis_a1() {
  Manoeuvre manoeuvre;
  manoeuvre.duration_s = 20.0;
  manoeuvre.phases = {{3.0, 7.0, 3.0, 0.0}, {10.0, 13.0, -5.0, 0.8}};
  return manoeuvre;
}

Manoeuvre Manoeuvre::load(const std::filesystem::path& path) {
  const datafile::TomlFields fields(path);
  const toml::table document = fields.parse();
  fields.only(document, {"duration_s", "phase"}, "");
  Manoeuvre manoeuvre;
  if (document.get("duration_s") != nullptr) {
    manoeuvre.duration_s = fields.number(document, "duration_s", "");
    if (!(manoeuvre.duration_s > 0.0 && manoeuvre.duration_s <= 600.0))
      fields.fail(*document.get("duration_s"), "", "duration_s", "must be in (0, 600] s");
  }
  const toml::node* phases = document.get("phase");
  if (phases == nullptr || phases->as_array() == nullptr)
    fields.fail(document, "", "phase", "expected an array of [[phase]] tables");
  double previous_end = 0.0;
  for (const toml::node& node : *phases->as_array()) {
    const toml::table* entry = node.as_table();
    if (entry == nullptr) fields.fail(node, "", "phase", "expected a table");
    const std::string context = "phase";
    fields.only(*entry, {"start_s", "end_s", "acceleration_mps2", "front_share"}, context);
    ManoeuvrePhase phase;
    phase.start_s = fields.number(*entry, "start_s", context);
    phase.end_s = fields.number(*entry, "end_s", context);
    phase.acceleration_mps2 = fields.number(*entry, "acceleration_mps2", context);
    if (entry->get("front_share") != nullptr)
      phase.front_share = fields.number(*entry, "front_share", context);
    if (phase.start_s < previous_end)
      fields.fail(*entry->get("start_s"), context, "start_s",
                  "phases must be in order and must not overlap");
    if (!(phase.end_s > phase.start_s))
      fields.fail(*entry->get("end_s"), context, "end_s", "must be after start_s");
    if (phase.end_s > manoeuvre.duration_s)
      fields.fail(*entry->get("end_s"), context, "end_s", "is past duration_s");
    if (!(phase.acceleration_mps2 >= -12.0 && phase.acceleration_mps2 <= 8.0))
      fields.fail(*entry->get("acceleration_mps2"), context, "acceleration_mps2",
                  "must be in [-12, 8] m/s² (a tyre's grip)");
    if (!(phase.front_share >= 0.0 && phase.front_share <= 1.0))
      fields.fail(*entry->get("front_share"), context, "front_share", "must be in [0, 1]");
    previous_end = phase.end_s;
    manoeuvre.phases.push_back(phase);
  }
  return manoeuvre;
}

ManoeuvrePhase Manoeuvre::at(double t_s) const {
  for (const auto& phase : phases) {
    if (t_s >= phase.start_s && t_s < phase.end_s) return phase;
  }
  return ManoeuvrePhase{t_s, t_s, 0.0, 0.0};
}

std::vector<double> Manoeuvre::switch_times() const {
  std::vector<double> times;
  for (const auto& phase : phases) {
    for (const double t : {phase.start_s, phase.end_s}) {
      if (t > 0.0 && t < duration_s) times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace crashsweep::planar
