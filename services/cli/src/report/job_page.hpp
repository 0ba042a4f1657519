#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <crashsweep/criteria/colour_band.hpp>
#include <crashsweep/store/store.hpp>

#include "report_case.hpp"

namespace crashsweep::cli {

/// What the job page says of where its numbers come from.
struct JobPageContext {
  std::string stored_model_version;  ///< the model version the job was computed with
  std::string build_model_version;   ///< this build's (the reruns')
  std::vector<std::string> sampled;  ///< the parameters a [sample] design draws, if any
  std::string metric;                ///< what the heat map shows first
};

/// Writes `root`/index.html: the job's heat map of any two swept parameters for each metric in
/// `bands`' colours (the other swept parameters fixed at a value each; an ensemble's cells give
/// the median of their cases and its p10-p90 band), the legend, the sortable table of every case
/// with a link to each page in `pages`, and what the reruns found. Throws std::runtime_error if
/// it cannot be written.
void write_job_page(const std::filesystem::path& root, const store::JobSummary& job,
                    const std::vector<store::CaseRow>& rows, const std::vector<ReportCase>& pages,
                    const criteria::BandSet& bands, const JobPageContext& context);

}  // namespace crashsweep::cli
