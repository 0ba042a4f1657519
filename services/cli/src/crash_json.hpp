#pragma once

#include <nlohmann/json.hpp>

#include <crashsweep/sim/crash_case.hpp>

namespace crashsweep::cli {

/// A crash case's parameters under the names a job file and the store use (ptw_kph, ...).
nlohmann::ordered_json crash_case_json(const sim::CrashCase& crash);

/// A crash case's result: status, message, main_impact and floor_impact (each {hic15, hic36,
/// peak_g, a3ms_g, start_s, ...} or null), thac, chest, neck, femur, head rotation, the contact
/// summary, throw_distance_m, simulated_s, steps. The keys the service stores; cpu_s is added by
/// the caller that measured it.
nlohmann::ordered_json crash_result_json(const sim::CrashResult& result);

/// The result as a row of thesis Table 7-1, with the rest of the summary below it.
std::string crash_table_text(const sim::CrashCase& crash, const nlohmann::ordered_json& result);

}  // namespace crashsweep::cli
