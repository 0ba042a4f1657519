#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <crashsweep/study/job_file.hpp>

struct sqlite3;

namespace crashsweep::store {

/// The store cannot do what was asked (it says what and why).
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The criteria users sort and pivot on, as typed columns (null where a phase did not happen).
struct CaseMetrics {
  std::optional<double> hic15_main;
  std::optional<double> hic36_main;
  std::optional<double> peak_g_main;
  std::optional<double> hic15_floor;
  std::optional<double> hic36_floor;
  std::optional<double> peak_g_floor;
  std::optional<double> thac;
  std::optional<double> throw_distance_m;
};

/// A metric's name (as workers report it and queries show it) and its field: the one table of
/// the typed columns, in the store's column order (the six head criteria first).
struct MetricColumn {
  const char* name;
  std::optional<double> CaseMetrics::*field;
};
inline constexpr std::array<MetricColumn, 8> kMetricColumns{{
    {"hic15_main", &CaseMetrics::hic15_main},
    {"hic36_main", &CaseMetrics::hic36_main},
    {"peak_g_main", &CaseMetrics::peak_g_main},
    {"hic15_floor", &CaseMetrics::hic15_floor},
    {"hic36_floor", &CaseMetrics::hic36_floor},
    {"peak_g_floor", &CaseMetrics::peak_g_floor},
    {"thac", &CaseMetrics::thac},
    {"throw_distance_m", &CaseMetrics::throw_distance_m},
}};

/// What a finished case produced, as the worker reports it: status "ok", "diverged" or
/// "failed", the message, its metrics, and the whole result as JSON.
struct CaseOutcome {
  std::int64_t job_id = 0;
  std::int64_t case_index = 0;
  std::int64_t attempt = 1;
  std::string worker;
  std::string status = "ok";
  std::string message;
  CaseMetrics metrics;
  double simulated_s = 0.0;
  double cpu_s = 0.0;
  std::string result_json = "{}";
};

/// A job as stored, with its progress.
struct JobSummary {
  std::int64_t id = 0;
  std::string name;
  std::string scenario;
  std::string state;  ///< "running", "done" (every case terminal) or "cancelled"
  std::int64_t cases = 0;
  std::int64_t done = 0;           ///< terminal with status ok
  std::int64_t failed = 0;         ///< terminal with status diverged or failed
  std::int64_t reused = 0;         ///< taken from stored results when the job was created
  std::vector<std::string> swept;  ///< the parameters the job's sweep varies, in file order
};

/// A case handed to a worker: the attempt numbers a case's hand-outs 1, 2, ...
struct Handout {
  std::int64_t job_id = 0;
  std::int64_t case_index = 0;
  std::string worker;
  std::int64_t attempt = 1;
};

/// A case that still needs a result.
struct PendingCase {
  std::int64_t case_index = 0;
  std::string key;
  std::string parameters_json;
  std::int64_t attempt = 0;  ///< attempts handed out so far
};

/// One row of a query: a case with its parameters and, once it ran, its result.
struct CaseRow {
  std::string job;
  std::int64_t case_index = 0;
  std::string status;  ///< "pending", "running", or the result's status
  std::string parameters_json;
  std::string message;
  CaseMetrics metrics;
  double cpu_s = 0.0;
  std::string result_json;   ///< the whole result as the worker reported it (empty before)
  std::string worker;        ///< who ran it (or runs it now)
  std::int64_t attempt = 0;  ///< hand-outs so far (more than 1: it was re-assigned)
};

/// A case's parameters from the JSON object the store keeps them as (PendingCase and CaseRow
/// parameters_json). Throws StoreError if the text is not such an object.
study::CaseParameters parse_parameters(const std::string& parameters_json);

/// The summary store (DESIGN 3.4): SQLite in WAL mode, one writer. Jobs, their cases (with the
/// canonical key of each) and results kept by case key, so that a rerun or an overlapping sweep
/// reuses what is stored. Every write is one transaction; writing the same result twice changes
/// nothing; a case keeps exactly one terminal result.
class Store {
 public:
  /// Opens (creating if needed) the store at `path`. Throws StoreError if it cannot.
  explicit Store(const std::filesystem::path& path);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  /// Stores a job and its cases, in one transaction. A case whose key already has a stored
  /// result is finished at once (counted as reused). A job of the same name and the same file
  /// is the same job: it is returned as it is. Throws StoreError if the name is taken by a
  /// different job file.
  JobSummary create_job(const study::Job& job, const std::string& model_version);

  /// Marks cases as handed out (the coordinator's lease), in one transaction. A hand-out of a
  /// case that is terminal, or not newer than its latest, changes nothing.
  void mark_running(const std::vector<Handout>& handouts);

  /// Records a batch of outcomes in one transaction. An outcome for a case that is already
  /// terminal, or of an attempt older than the case's latest, is ignored (a late result of a
  /// superseded attempt). Returns how many were recorded.
  std::size_t record_outcomes(const std::vector<CaseOutcome>& outcomes);

  /// Cases of a job without a terminal result, in case order.
  [[nodiscard]] std::vector<PendingCase> pending_cases(std::int64_t job_id) const;
  /// Jobs not yet done or cancelled (what a restarted coordinator resumes).
  [[nodiscard]] std::vector<JobSummary> unfinished_jobs() const;
  /// A job by name or id; std::nullopt if there is none.
  [[nodiscard]] std::optional<JobSummary> job(const std::string& name_or_id) const;
  [[nodiscard]] std::vector<JobSummary> jobs() const;
  /// The cases of a job with their results, in case order.
  [[nodiscard]] std::vector<CaseRow> rows(std::int64_t job_id) const;
  void cancel(std::int64_t job_id);
  /// Makes a cancelled job running again (its remaining cases are to be run).
  void reopen(std::int64_t job_id);

 private:
  void execute(const char* sql) const;
  [[nodiscard]] JobSummary summary(std::int64_t job_id) const;
  void refresh_state(std::int64_t job_id);

  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace crashsweep::store
