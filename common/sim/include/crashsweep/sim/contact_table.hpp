#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <crashsweep/datafile/toml_fields.hpp>
#include <crashsweep/sim/contact_law.hpp>

namespace crashsweep::sim {

/// A model data file that cannot be used: what() reads "FILE:LINE: key: reason".
using DataFileError = datafile::DataFileError;

/// Contact laws per unordered pair of contact classes ("head", "helmet", "rigid", "road", ...).
class ContactTable {
 public:
  /// Reads a table such as common/sim/data/contact_laws.toml: an array `pair` of tables with
  /// `a`, `b` (a class or an array of classes sharing the law), `stiffness`, `exponent`, `damping`,
  /// `damping_depth`, `friction`, `friction_velocity`. Throws DataFileError naming file, line and
  /// key for a missing or wrongly typed key, an unknown key, an out-of-range value or a pair given
  /// twice.
  static ContactTable load(const std::filesystem::path& path);

  /// The law between classes `a` and `b` in either order. Throws std::out_of_range if none.
  [[nodiscard]] const ContactLaw& law(const std::string& a, const std::string& b) const;

  /// Replaces (or adds) the law of a pair, e.g. for a case's contact damping override.
  void set(const std::string& a, const std::string& b, const ContactLaw& law);

  /// Sets the friction coefficient of the pairs of `b` with each of `classes` that the table has
  /// (a case's body-on-road friction). Throws std::invalid_argument for a negative or non-finite
  /// coefficient.
  void set_friction(const std::vector<std::string>& classes, const std::string& b,
                    double friction_coefficient);

 private:
  std::map<std::pair<std::string, std::string>, ContactLaw> laws_;
};

/// The directory of the model data files (see layout::model_data_dir): $CRASHSWEEP_DATA_DIR if
/// set, else share/crashsweep/model beside the running program.
/// @throws std::runtime_error if that folder does not exist.
std::filesystem::path model_data_dir();

}  // namespace crashsweep::sim
