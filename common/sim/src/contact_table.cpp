#include <cstdlib>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>

#include <crashsweep/sim/contact_table.hpp>

namespace crashsweep::sim {
namespace {

std::pair<std::string, std::string> ordered(const std::string& a, const std::string& b) {
  return a < b ? std::pair{a, b} : std::pair{b, a};
}

[[noreturn]] void fail(const std::filesystem::path& path, const toml::source_region& where,
                       const std::string& key, const std::string& reason) {
  throw DataFileError(fmt::format("{}:{}: {}: {}", path.string(), where.begin.line, key, reason));
}

}  // namespace

ContactTable ContactTable::load(const std::filesystem::path& path) {
  toml::table document;
  try {
    document = toml::parse_file(path.string());
  } catch (const toml::parse_error& error) {
    throw DataFileError(
        fmt::format("{}:{}: {}", path.string(), error.source().begin.line, error.description()));
  }
  const toml::array* pairs = document["pair"].as_array();
  if (pairs == nullptr)
    fail(path, document.source(), "pair", "expected an array of [[pair]] tables");

  static const std::set<std::string> allowed_keys{"a",         "b",
                                                  "stiffness", "exponent",
                                                  "damping",   "damping_depth",
                                                  "friction",  "friction_velocity"};
  ContactTable table;
  for (const toml::node& node : *pairs) {
    const toml::table* entry = node.as_table();
    if (entry == nullptr) fail(path, node.source(), "pair", "expected a table");
    for (const auto& [key, value] : *entry) {
      if (!allowed_keys.contains(std::string(key.str())))
        fail(path, value.source(), std::string(key.str()), "unknown key");
    }
    const auto text = [&](const char* key) {
      const auto* value = entry->get(key);
      if (value == nullptr) fail(path, entry->source(), key, "missing");
      if (!value->is_string()) fail(path, value->source(), key, "expected a string");
      return value->as_string()->get();
    };
    const auto number = [&](const char* key) {
      const auto* value = entry->get(key);
      if (value == nullptr) fail(path, entry->source(), key, "missing");
      if (!value->is_number()) fail(path, value->source(), key, "expected a number");
      const double result = value->value<double>().value();
      if (!std::isfinite(result)) fail(path, value->source(), key, "must be finite");
      return result;
    };
    ContactLaw law;
    const std::string a = text("a");
    const std::string b = text("b");
    law.stiffness = number("stiffness");
    law.exponent = number("exponent");
    law.damping_nspm = number("damping");
    law.damping_depth_m = number("damping_depth");
    law.friction_coefficient = number("friction");
    law.friction_velocity_mps = number("friction_velocity");
    try {
      require_valid(law, fmt::format("{}/{}", a, b).c_str());
    } catch (const std::invalid_argument& error) {
      fail(path, entry->source(), "pair", error.what());
    }
    if (!table.laws_.emplace(ordered(a, b), law).second) {
      fail(path, entry->source(), "pair", fmt::format("{}/{} is given twice", a, b));
    }
  }
  return table;
}

const ContactLaw& ContactTable::law(const std::string& a, const std::string& b) const {
  const auto found = laws_.find(ordered(a, b));
  if (found == laws_.end()) throw std::out_of_range(fmt::format("no contact law for {}/{}", a, b));
  return found->second;
}

void ContactTable::set(const std::string& a, const std::string& b, const ContactLaw& law) {
  require_valid(law, fmt::format("{}/{}", a, b).c_str());
  laws_[ordered(a, b)] = law;
}

std::filesystem::path model_data_dir() {
  if (const char* dir = std::getenv("CRASHSWEEP_DATA_DIR"); dir != nullptr && *dir != '\0')
    return dir;
  return CRASHSWEEP_SOURCE_DATA_DIR;
}

}  // namespace crashsweep::sim
