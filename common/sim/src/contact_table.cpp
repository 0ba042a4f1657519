#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include <crashsweep/datafile/toml_fields.hpp>
#include <crashsweep/layout/install_layout.hpp>
#include <crashsweep/sim/contact_table.hpp>

namespace crashsweep::sim {
namespace {

std::pair<std::string, std::string> ordered(const std::string& a, const std::string& b) {
  return a < b ? std::pair{a, b} : std::pair{b, a};
}

}  // namespace

ContactTable ContactTable::load(const std::filesystem::path& path) {
  const datafile::TomlFields fields(path);
  const toml::table document = fields.parse();
  const toml::array* pairs = document["pair"].as_array();
  if (pairs == nullptr) fields.fail(document, "", "pair", "expected an array of [[pair]] tables");

  ContactTable table;
  for (const toml::node& node : *pairs) {
    const toml::table* entry = node.as_table();
    if (entry == nullptr) fields.fail(node, "", "pair", "expected a table");
    fields.only(*entry,
                {"a", "b", "stiffness", "exponent", "damping", "damping_depth", "friction",
                 "friction_velocity"},
                "");
    ContactLaw law;
    const std::string a = fields.text(*entry, "a", "");
    // b may list several classes that share the law
    std::vector<std::string> others;
    const toml::node& b_node = fields.required(*entry, "b", "");
    if (const toml::array* list = b_node.as_array(); list != nullptr && !list->empty()) {
      for (const toml::node& item : *list) {
        if (!item.is_string()) fields.fail(item, "", "b", "expected a string or strings");
        others.push_back(item.as_string()->get());
      }
    } else {
      others.push_back(fields.text(*entry, "b", ""));
    }
    law.stiffness = fields.number(*entry, "stiffness", "");
    law.exponent = fields.number(*entry, "exponent", "");
    law.damping_nspm = fields.number(*entry, "damping", "");
    law.damping_depth_m = fields.number(*entry, "damping_depth", "");
    law.friction_coefficient = fields.number(*entry, "friction", "");
    law.friction_velocity_mps = fields.number(*entry, "friction_velocity", "");
    for (const std::string& b : others) {
      try {
        require_valid(law, fmt::format("{}/{}", a, b).c_str());
      } catch (const std::invalid_argument& error) {
        fields.fail(*entry, "", "pair", error.what());
      }
      if (!table.laws_.emplace(ordered(a, b), law).second)
        fields.fail(*entry, "", "pair", fmt::format("{}/{} is given twice", a, b));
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

std::filesystem::path model_data_dir() { return layout::model_data_dir(); }

void ContactTable::set_friction(const std::vector<std::string>& classes, const std::string& b,
                                double friction_coefficient) {
  if (!(friction_coefficient >= 0.0) || !std::isfinite(friction_coefficient))
    throw std::invalid_argument("a friction coefficient must be finite and 0 or more");
  for (auto& [pair, law] : laws_) {
    for (const auto& a : classes) {
      if ((pair.first == a && pair.second == b) || (pair.first == b && pair.second == a))
        law.friction_coefficient = friction_coefficient;
    }
  }
}

}  // namespace crashsweep::sim
