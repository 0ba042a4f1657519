#pragma once

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace crashsweep::study {

/// A case parameter's value: a number (SI, or km/h and g where its name says so), a flag or a
/// name.
using ParameterValue = std::variant<double, bool, std::string>;

/// A case's parameters by name, in name order (the canonical order).
using CaseParameters = std::map<std::string, ParameterValue>;

/// What one case parameter of a scenario may be.
struct ParameterSpec {
  enum class Kind { kNumber, kFlag, kName };
  std::string name;  ///< with its unit: ptw_kph, vehicle_braking_g, duration_s, offset_m, ...
  Kind kind = Kind::kNumber;
  std::optional<ParameterValue> default_value;  ///< absent: the model's own value applies
  double min = 0.0;                             ///< numbers: the valid range, inclusive
  double max = 0.0;
  std::vector<std::string> names;  ///< names: the allowed values (empty: any non-empty name)
  std::string description;
};

/// The scenarios a job may sweep and the parameters of each.
const std::vector<std::string>& scenarios();

/// The parameters of `scenario`. Throws std::invalid_argument for an unknown scenario.
const std::vector<ParameterSpec>& parameters_of(const std::string& scenario);

/// A value as canonical text: numbers with 17 significant digits, true/false, names as they are.
std::string canonical_text(const ParameterValue& value);

/// The canonical identity of a case: scenario, model version and every parameter (defaults
/// filled in) as "name=value" in name order, and its 64-bit FNV-1a hash as 16 hex digits. Equal
/// cases of any job share it; a changed model version changes it.
struct CaseKey {
  std::string text;
  std::string hash;
};
CaseKey case_key(const std::string& scenario, const std::string& model_version,
                 const CaseParameters& parameters);

}  // namespace crashsweep::study
