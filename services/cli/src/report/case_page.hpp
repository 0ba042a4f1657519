#pragma once

#include <filesystem>

#include <crashsweep/criteria/colour_band.hpp>
#include <crashsweep/store/store.hpp>

#include "report_case.hpp"

namespace crashsweep::cli {

/// Writes one case's page under `root` (case_page_path) with its data script beside it: the
/// criteria stored and rerun, the traces with their HIC windows, the upper neck against Table
/// 4-14, the contact timeline, the 3-D replay and the key frames (crashes); the head trace
/// (drops and headform tests); the six plots of thesis Figures A2-A7 (rides). Throws
/// std::runtime_error if a file cannot be written.
void write_case_page(const std::filesystem::path& root, const store::JobSummary& job,
                     const ReportCase& report_case, const criteria::BandSet& bands);

}  // namespace crashsweep::cli
