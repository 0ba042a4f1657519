#include "job_page.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "markup_text.hpp"
#include "output_file.hpp"

namespace crashsweep::cli {
namespace {

using Json = nlohmann::ordered_json;

Json bands_json(const criteria::MetricBands& bands) {
  Json edges = Json::array();
  for (const criteria::BandEdge& edge : bands.edges)
    edges.push_back({{"limit", edge.limit},
                     {"inclusive", edge.up_to_and_including},
                     {"colour", criteria::to_string(edge.colour)}});
  if (edges.empty()) return nullptr;
  return {{"edges", std::move(edges)}, {"above", criteria::to_string(bands.above)}};
}

Json parameter_json(const study::ParameterValue& value) {
  return std::visit([](const auto& v) { return Json(v); }, value);
}

}  // namespace

void write_job_page(const std::filesystem::path& root, const store::JobSummary& job,
                    const std::vector<store::CaseRow>& rows, const std::vector<ReportCase>& pages,
                    const criteria::BandSet& bands, const JobPageContext& context) {
  std::set<std::int64_t> with_page;
  for (const ReportCase& page : pages) with_page.insert(page.stored.case_index);
  // the metrics some case of the job has, in the table's order
  std::vector<std::string> metrics;
  for (const study::MetricColumn& column : study::kMetricColumns) {
    const bool present = std::any_of(rows.begin(), rows.end(), [&](const store::CaseRow& row) {
      return (row.metrics.*column.field).has_value();
    });
    if (present) metrics.emplace_back(column.name);
  }
  if (metrics.empty()) metrics.emplace_back(context.metric);

  Json data;
  data["name"] = job.name;
  data["scenario"] = job.scenario;
  data["metric"] = context.metric;
  data["metrics"] = metrics;
  data["swept"] = job.swept;
  data["sampled"] = context.sampled;
  data["bands"] = {{"name", bands.name},
                   {"source", bands.source},
                   {"hic", bands_json(bands.hic)},
                   {"peak_g", bands_json(bands.peak_g)}};
  Json cases = Json::array();
  for (const store::CaseRow& row : rows) {
    const study::CaseParameters parameters = store::parse_parameters(row.parameters_json);
    Json shown_parameters = Json::object();
    for (const std::string& name : job.swept)
      shown_parameters[name] = parameter_json(parameters.at(name));
    for (const std::string& name : context.sampled)
      shown_parameters[name] = parameter_json(parameters.at(name));
    Json values = Json::object();
    for (const study::MetricColumn& column : study::kMetricColumns) {
      if (const std::optional<double>& value = row.metrics.*column.field)
        values[column.name] = *value;
    }
    cases.push_back(
        {{"index", row.case_index},
         {"status", row.status},
         {"parameters", std::move(shown_parameters)},
         {"metrics", std::move(values)},
         {"page", with_page.contains(row.case_index) ? Json(case_page_path(row.case_index))
                                                     : Json(nullptr)}});
  }
  data["cases"] = std::move(cases);

  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n"
      "<link rel=\"stylesheet\" href=\"assets/report.css\">\n</head>\n<body>\n<h1>{0}</h1>\n"
      "<p class=\"meta\">scenario {1}; {2} cases: {3} ok, {4} failed or diverged, {5} not run; "
      "computed with model {6}</p>\n",
      markup_escaped(job.name), markup_escaped(job.scenario), job.cases, job.done, job.failed,
      job.cases - job.done - job.failed, markup_escaped(context.stored_model_version));
  std::size_t differing = 0;
  for (const ReportCase& page : pages) differing += page.differences.empty() ? 0U : 1U;
  if (context.stored_model_version != context.build_model_version)
    html += fmt::format(
        "<div class=\"mismatch\" id=\"model-check\">This report was made by a build of model {}, "
        "not the job's {}: its reruns may differ.</div>\n",
        markup_escaped(context.build_model_version), markup_escaped(context.stored_model_version));
  if (differing == 0) {
    html += fmt::format(
        "<div class=\"match\" id=\"check\">The {} cases with a page were rerun from their stored "
        "parameters: every one equals its stored result bit for bit.</div>\n",
        pages.size());
  } else {
    html += fmt::format(
        "<div class=\"mismatch\" id=\"check\"><strong>{} of the {} cases rerun differ from their "
        "stored results:</strong><ul>\n",
        differing, pages.size());
    for (const ReportCase& page : pages) {
      if (page.differences.empty()) continue;
      html += fmt::format("<li><a href=\"{}\">case {}</a>: {}</li>\n",
                          case_page_path(page.stored.case_index), page.stored.case_index,
                          markup_escaped(page.differences.front()));
    }
    html += "</ul></div>\n";
  }
  html +=
      "<h2>Heat map</h2>\n<div class=\"controls\" id=\"heatmap-controls\"></div>\n"
      "<div id=\"heatmap-box\"></div>\n<p class=\"legend\" id=\"heatmap-legend\"></p>\n"
      "<h2>Cases</h2>\n<p class=\"note\">Click a column's name to sort by it. The cases with a "
      "number underlined have a page: their traces, contacts and replay.</p>\n"
      "<div id=\"table-box\"></div>\n"
      "<p class=\"note\">Made by crashsweep report. The replay draws with three.js (MIT licence: "
      "<a href=\"assets/three.LICENSE.txt\">assets/three.LICENSE.txt</a>).</p>\n";
  html += "<script>window.CRASHSWEEP_JOB = " + script_json(data) + ";</script>\n";
  html += "<script src=\"assets/report.js\"></script>\n</body>\n</html>\n";
  write_output_file(root / "index.html", html);
}

}  // namespace crashsweep::cli
