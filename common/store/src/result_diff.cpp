#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <crashsweep/store/result_diff.hpp>

namespace crashsweep::store {
namespace {

// one spelling of a value: numbers in 12 significant digits, on/off as true/false
std::string canonical(const std::string& text) {
  if (text == "on") return "true";
  if (text == "off") return "false";
  try {
    std::size_t used = 0;
    const double number = std::stod(text, &used);
    if (used == text.size() && std::isfinite(number)) return fmt::format("{:.12g}", number);
  } catch (const std::exception&) {
  }
  return text;
}

std::string canonical(const nlohmann::json& value) {
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number()) return fmt::format("{:.12g}", value.get<double>());
  if (value.is_string()) return canonical(value.get<std::string>());
  return value.dump();
}

// the cells of a CSV line (a cell may be quoted, "" inside quotes a quote)
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace

std::map<std::string, std::string> parameter_texts(const std::string& parameters_json) {
  std::map<std::string, std::string> texts;
  const nlohmann::json parameters = nlohmann::json::parse(parameters_json);
  for (const auto& [key, value] : parameters.items()) texts[key] = canonical(value);
  return texts;
}

std::string describe_case(const std::map<std::string, std::string>& parameters,
                          const std::vector<std::string>& keys) {
  std::string text;
  for (const auto& key : keys) {
    const auto found = parameters.find(key);
    if (found != parameters.end()) text += (text.empty() ? "" : " ") + key + "=" + found->second;
  }
  return text;
}

ResultSet result_set_of_store(const std::filesystem::path& path, const std::string& job_name) {
  if (!std::filesystem::is_regular_file(path))
    throw std::invalid_argument(fmt::format("no store at {}", path.string()));
  const Store store(path, StoreOptions{.read_only = true});
  std::optional<JobSummary> job;
  if (job_name.empty()) {
    job = store.latest_job();
  } else {
    job = store.job(job_name);
  }
  if (!job)
    throw std::invalid_argument(
        fmt::format("{}: no job {}", path.string(), job_name.empty() ? "in the store" : job_name));
  ResultSet set;
  set.source = fmt::format("{} job {}", path.string(), job->name);
  set.model_version = store.model_version(job->id);
  store.each_row(job->id, false, [&](const CaseRow& row) {
    ResultRow result;
    result.parameters = parameter_texts(row.parameters_json);
    result.status = row.status;
    result.message = row.message;
    for (const auto& column : study::kMetricColumns)
      result.metrics[column.name] = row.metrics.*column.field;
    set.rows.push_back(std::move(result));
  });
  return set;
}

ResultSet result_set_of_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot be read", path.string()));
  ResultSet set;
  set.source = path.string();
  std::string line;
  std::vector<std::string> header;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    const auto cells = csv_cells(line);
    if (header.empty()) {
      header = cells;
      for (const char* required : {"job", "case_index", "status"}) {
        if (std::find(header.begin(), header.end(), required) == header.end())
          throw std::invalid_argument(fmt::format("{}:{}: no column {} (a CSV of crashsweep query)",
                                                  path.string(), number, required));
      }
      continue;
    }
    if (cells.size() != header.size())
      throw std::invalid_argument(fmt::format("{}:{}: {} cells where the header has {}",
                                              path.string(), number, cells.size(), header.size()));
    ResultRow row;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& name = header[i];
      if (name == "job" || name == "case_index") continue;
      if (name == "status") {
        row.status = cells[i];
      } else if (study::find_metric(name) != nullptr) {
        const std::string& cell = cells[i];
        if (cell.empty() || cell == "-" || cell == "null") {
          row.metrics[name] = std::nullopt;
          continue;
        }
        try {
          std::size_t used = 0;
          row.metrics[name] = std::stod(cell, &used);
          if (used != cell.size()) throw std::invalid_argument("trailing text");
        } catch (const std::exception&) {
          throw std::invalid_argument(
              fmt::format("{}:{}: {}: '{}' is not a number", path.string(), number, name, cell));
        }
      } else {
        row.parameters[name] = canonical(cells[i]);
      }
    }
    set.rows.push_back(std::move(row));
  }
  if (header.empty()) throw std::invalid_argument(fmt::format("{}: empty", path.string()));
  return set;
}

DiffReport diff_results(const ResultSet& baseline, const ResultSet& current,
                        const std::vector<std::string>& metrics, const Tolerance& tolerance) {
  DiffReport report;
  report.baseline_model = baseline.model_version;
  report.current_model = current.model_version;
  // the parameters every case of both sides names
  std::set<std::string> common;
  bool first = true;
  for (const ResultSet* side : {&baseline, &current}) {
    for (const auto& row : side->rows) {
      std::set<std::string> keys;
      for (const auto& [key, value] : row.parameters) keys.insert(key);
      if (first) {
        common = keys;
        first = false;
      } else {
        std::set<std::string> both;
        std::set_intersection(common.begin(), common.end(), keys.begin(), keys.end(),
                              std::inserter(both, both.begin()));
        common = std::move(both);
      }
    }
  }
  report.match_on.assign(common.begin(), common.end());
  // the metrics: those asked for, or every one both sides carry
  if (metrics.empty()) {
    for (const auto& column : study::kMetricColumns) {
      const auto carries = [&](const ResultSet& side) {
        return !side.rows.empty() && side.rows.front().metrics.contains(column.name);
      };
      if (carries(baseline) && carries(current)) report.metrics.emplace_back(column.name);
    }
  } else {
    for (const auto& metric : metrics) {
      if (study::find_metric(metric) == nullptr)
        throw std::invalid_argument(fmt::format("unknown metric '{}'", metric));
    }
    report.metrics = metrics;
  }
  const auto key_of = [&](const ResultRow& row) {
    std::map<std::string, std::string> key;
    for (const auto& name : report.match_on) key[name] = row.parameters.at(name);
    return key;
  };
  const auto index = [&](const ResultSet& side) {
    std::map<std::map<std::string, std::string>, const ResultRow*> by_key;
    for (const auto& row : side.rows) {
      if (!by_key.emplace(key_of(row), &row).second)
        throw std::invalid_argument(fmt::format(
            "{}: two cases with {}: the parameters both sides name do not tell them apart",
            side.source, describe_case(row.parameters, report.match_on)));
    }
    return by_key;
  };
  const auto old_rows = index(baseline);
  const auto new_rows = index(current);
  for (const auto& [key, old_row] : old_rows) {
    const auto found = new_rows.find(key);
    if (found == new_rows.end()) {
      Difference only;
      only.kind = Difference::Kind::kOnlyBaseline;
      only.parameters = key;
      only.baseline_status = old_row->status;
      report.differences.push_back(only);
      continue;
    }
    const ResultRow& new_row = *found->second;
    report.matched.push_back(key);
    if (old_row->status != new_row.status) {
      Difference status;
      status.kind = Difference::Kind::kStatus;
      status.parameters = key;
      status.baseline_status = old_row->status;
      status.current_status = new_row.status;
      report.differences.push_back(status);
    }
    for (const auto& metric : report.metrics) {
      const auto value = [&](const ResultRow& row) -> std::optional<double> {
        const auto cell = row.metrics.find(metric);
        return cell == row.metrics.end() ? std::nullopt : cell->second;
      };
      const std::optional<double> old_value = value(*old_row);
      const std::optional<double> new_value = value(new_row);
      const bool same = old_value.has_value() == new_value.has_value() &&
                        (!old_value || std::abs(*new_value - *old_value) <=
                                           tolerance.atol + tolerance.rtol * std::abs(*old_value));
      if (same) continue;
      Difference moved;
      moved.kind = Difference::Kind::kMoved;
      moved.parameters = key;
      moved.metric = metric;
      moved.baseline = old_value;
      moved.current = new_value;
      moved.baseline_status = old_row->status;
      moved.current_status = new_row.status;
      report.differences.push_back(moved);
    }
  }
  for (const auto& [key, new_row] : new_rows) {
    if (old_rows.contains(key)) continue;
    Difference only;
    only.kind = Difference::Kind::kOnlyCurrent;
    only.parameters = key;
    only.current_status = new_row->status;
    report.differences.push_back(only);
  }
  return report;
}

}  // namespace crashsweep::store
