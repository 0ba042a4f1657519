#include "report_case.hpp"

#include <fmt/format.h>

namespace crashsweep::cli {
namespace {

std::string value_text(const std::optional<double>& value) {
  return value ? fmt::format("{:.17g}", *value) : std::string("none");
}

}  // namespace

std::vector<std::string> rerun_differences(const store::CaseRow& stored,
                                           const runner::CaseRun& rerun) {
  std::vector<std::string> differences;
  const std::string status = study::to_string(rerun.outcome.status);
  if (stored.status != status)
    differences.push_back(fmt::format("status: stored {}, rerun {}", stored.status, status));
  for (const study::MetricColumn& column : study::kMetricColumns) {
    const std::optional<double>& before = stored.metrics.*column.field;
    const std::optional<double>& now = rerun.outcome.metrics.*column.field;
    if (before != now)
      differences.push_back(
          fmt::format("{}: stored {}, rerun {}", column.name, value_text(before), value_text(now)));
  }
  return differences;
}

std::string case_page_path(std::int64_t case_index) {
  return fmt::format("cases/case-{:04d}.html", case_index);
}

}  // namespace crashsweep::cli
