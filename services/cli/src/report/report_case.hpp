#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <crashsweep/runner/run_case.hpp>
#include <crashsweep/store/store.hpp>

namespace crashsweep::cli {

/// A selected case of a report: as stored, as rerun, and how the two compare.
struct ReportCase {
  store::CaseRow stored;
  runner::CaseRun rerun;
  /// What differs between the stored result and the rerun ("hic15_main: stored 1667.21, rerun
  /// 1667.35"); empty if they are the same bit for bit.
  std::vector<std::string> differences;
};

/// The differences between a stored case and its rerun: the status, and every metric of
/// study::kMetricColumns compared exactly (the same build reruns a case bit for bit).
std::vector<std::string> rerun_differences(const store::CaseRow& stored,
                                           const runner::CaseRun& rerun);

/// Where a case's page sits under the report's folder: "cases/case-0007.html".
std::string case_page_path(std::int64_t case_index);

}  // namespace crashsweep::cli
