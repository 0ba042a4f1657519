#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <crashsweep/store/store.hpp>

namespace crashsweep::store {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS jobs (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  scenario TEXT NOT NULL,
  spec_text TEXT NOT NULL,
  model_version TEXT NOT NULL,
  swept_json TEXT NOT NULL,
  state TEXT NOT NULL,
  reused INTEGER NOT NULL DEFAULT 0
);
CREATE TABLE IF NOT EXISTS cases (
  job_id INTEGER NOT NULL REFERENCES jobs(id),
  case_index INTEGER NOT NULL,
  key TEXT NOT NULL,
  key_text TEXT NOT NULL,
  parameters_json TEXT NOT NULL,
  state TEXT NOT NULL,            -- pending, running, done
  attempt INTEGER NOT NULL DEFAULT 0,
  worker TEXT,
  PRIMARY KEY (job_id, case_index)
);
CREATE INDEX IF NOT EXISTS cases_by_key ON cases(key);
CREATE TABLE IF NOT EXISTS results (
  key TEXT PRIMARY KEY,
  status TEXT NOT NULL,           -- ok, diverged, failed
  message TEXT NOT NULL,
  hic15_main REAL, hic36_main REAL, peak_g_main REAL,
  hic15_floor REAL, hic36_floor REAL, peak_g_floor REAL,
  thac REAL, throw_distance_m REAL,
  simulated_s REAL NOT NULL, cpu_s REAL NOT NULL,
  result_json TEXT NOT NULL,
  worker TEXT
);
)sql";

// a prepared statement, finalized on every path out
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK)
      throw StoreError(fmt::format("store: cannot prepare '{}': {}", sql, sqlite3_errmsg(db)));
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t value) {
    check(sqlite3_bind_int64(statement_, index, value));
    return *this;
  }
  Statement& bind(int index, const std::string& value) {
    check(sqlite3_bind_text(statement_, index, value.c_str(), static_cast<int>(value.size()),
                            SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bind(int index, double value) {
    check(sqlite3_bind_double(statement_, index, value));
    return *this;
  }
  Statement& bind(int index, const std::optional<double>& value) {
    check(value ? sqlite3_bind_double(statement_, index, *value)
                : sqlite3_bind_null(statement_, index));
    return *this;
  }
  /// Steps once: true while there is a row.
  bool step() {
    const int code = sqlite3_step(statement_);
    if (code == SQLITE_ROW) return true;
    if (code == SQLITE_DONE) return false;
    throw StoreError(fmt::format("store: {}", sqlite3_errmsg(db_)));
  }
  void reset() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
  }
  [[nodiscard]] std::int64_t integer(int column) const {
    return sqlite3_column_int64(statement_, column);
  }
  [[nodiscard]] std::string text(int column) const {
    const auto* value = sqlite3_column_text(statement_, column);
    return value == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(value));
  }
  [[nodiscard]] std::optional<double> real(int column) const {
    if (sqlite3_column_type(statement_, column) == SQLITE_NULL) return std::nullopt;
    return sqlite3_column_double(statement_, column);
  }

 private:
  void check(int code) const {
    if (code != SQLITE_OK) throw StoreError(fmt::format("store: {}", sqlite3_errmsg(db_)));
  }
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT, rolled back if anything throws
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { run("BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (!committed_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    run("COMMIT");
    committed_ = true;
  }

 private:
  void run(const char* sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string message = error != nullptr ? error : "unknown error";
      sqlite3_free(error);
      throw StoreError(fmt::format("store: {}: {}", sql, message));
    }
  }
  sqlite3* db_;
  bool committed_ = false;
};

nlohmann::ordered_json parameters_json(const study::CaseParameters& parameters) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const auto& [name, value] : parameters) {
    if (const auto* number = std::get_if<double>(&value)) {
      json[name] = *number;
    } else if (const auto* flag = std::get_if<bool>(&value)) {
      json[name] = *flag;
    } else {
      json[name] = std::get<std::string>(value);
    }
  }
  return json;
}

}  // namespace

study::CaseParameters parse_parameters(const std::string& parameters_json) {
  study::CaseParameters parameters;
  const auto json = nlohmann::json::parse(parameters_json, nullptr, false);
  if (!json.is_object()) throw StoreError("store: case parameters are not a JSON object");
  for (const auto& [name, value] : json.items()) {
    if (value.is_boolean()) {
      parameters.emplace(name, value.get<bool>());
    } else if (value.is_number()) {
      parameters.emplace(name, value.get<double>());
    } else if (value.is_string()) {
      parameters.emplace(name, value.get<std::string>());
    } else {
      throw StoreError(
          fmt::format("store: case parameter {} is neither number, flag nor name", name));
    }
  }
  return parameters;
}

Store::Store(const std::filesystem::path& path) : path_(path) {
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(fmt::format("store {}: cannot open: {}", path.string(), message));
  }
  // one writer, readers beside it; wait for a lock rather than fail at once
  sqlite3_busy_timeout(db_, 5000);
  execute("PRAGMA journal_mode=WAL");
  execute("PRAGMA synchronous=NORMAL");
  execute("PRAGMA foreign_keys=ON");
  execute(kSchema);
}

Store::~Store() { sqlite3_close(db_); }

void Store::execute(const char* sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : "unknown error";
    sqlite3_free(error);
    throw StoreError(fmt::format("store {}: {}", path_.string(), message));
  }
}

JobSummary Store::create_job(const study::Job& job, const std::string& model_version) {
  {
    Statement existing(db_, "SELECT id, spec_text, model_version FROM jobs WHERE name = ?");
    existing.bind(1, job.name);
    if (existing.step()) {
      if (existing.text(1) != job.spec_text || existing.text(2) != model_version) {
        throw StoreError(fmt::format(
            "a different job named '{}' is in the store already (give the job another name)",
            job.name));
      }
      return summary(existing.integer(0));
    }
  }
  Transaction transaction(db_);
  Statement insert_job(db_,
                       "INSERT INTO jobs (name, scenario, spec_text, model_version, swept_json, "
                       "state) VALUES (?, ?, ?, ?, ?, 'running')");
  insert_job.bind(1, job.name)
      .bind(2, job.scenario)
      .bind(3, job.spec_text)
      .bind(4, model_version)
      .bind(5, nlohmann::json(job.swept).dump());
  insert_job.step();
  const std::int64_t job_id = sqlite3_last_insert_rowid(db_);

  Statement stored(db_, "SELECT 1 FROM results WHERE key = ?");
  Statement insert_case(db_,
                        "INSERT INTO cases (job_id, case_index, key, key_text, parameters_json, "
                        "state) VALUES (?, ?, ?, ?, ?, ?)");
  std::int64_t reused = 0;
  for (std::size_t i = 0; i < job.cases.size(); ++i) {
    const study::CaseKey key = study::case_key(job.scenario, model_version, job.cases[i]);
    stored.bind(1, key.hash);
    const bool known = stored.step();
    stored.reset();
    if (known) ++reused;
    insert_case.bind(1, job_id)
        .bind(2, static_cast<std::int64_t>(i))
        .bind(3, key.hash)
        .bind(4, key.text)
        .bind(5, parameters_json(job.cases[i]).dump())
        .bind(6, std::string(known ? "done" : "pending"));
    insert_case.step();
    insert_case.reset();
  }
  Statement set_reused(db_, "UPDATE jobs SET reused = ? WHERE id = ?");
  set_reused.bind(1, reused).bind(2, job_id);
  set_reused.step();
  refresh_state(job_id);
  transaction.commit();
  return summary(job_id);
}

void Store::mark_running(const std::vector<Handout>& handouts) {
  Transaction transaction(db_);
  Statement update(db_,
                   "UPDATE cases SET state = 'running', worker = ?, attempt = ? WHERE job_id = ? "
                   "AND case_index = ? AND state != 'done' AND attempt < ?");
  for (const Handout& handout : handouts) {
    update.bind(1, handout.worker)
        .bind(2, handout.attempt)
        .bind(3, handout.job_id)
        .bind(4, handout.case_index)
        .bind(5, handout.attempt);
    update.step();
    update.reset();
  }
  transaction.commit();
}

std::size_t Store::record_outcomes(const std::vector<CaseOutcome>& outcomes) {
  Transaction transaction(db_);
  Statement current(db_,
                    "SELECT key, state, attempt FROM cases WHERE job_id = ? AND case_index = ?");
  Statement insert_result(
      db_,
      "INSERT INTO results (key, status, message, hic15_main, hic36_main, peak_g_main, "
      "hic15_floor, hic36_floor, peak_g_floor, thac, throw_distance_m, simulated_s, cpu_s, "
      "result_json, worker) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) "
      "ON CONFLICT(key) DO NOTHING");
  Statement finish(
      db_, "UPDATE cases SET state = 'done', worker = ? WHERE job_id = ? AND case_index = ?");
  std::size_t recorded = 0;
  std::vector<std::int64_t> touched_jobs;
  for (const CaseOutcome& outcome : outcomes) {
    current.bind(1, outcome.job_id).bind(2, outcome.case_index);
    if (!current.step()) {
      current.reset();
      continue;  // not a case of this store
    }
    const std::string key = current.text(0);
    const bool terminal = current.text(1) == "done";
    const std::int64_t latest = current.integer(2);
    current.reset();
    // exactly one terminal result; a superseded attempt's late result does not count
    if (terminal || outcome.attempt < latest) continue;
    insert_result.bind(1, key)
        .bind(2, outcome.status)
        .bind(3, outcome.message)
        .bind(4, outcome.metrics.hic15_main)
        .bind(5, outcome.metrics.hic36_main)
        .bind(6, outcome.metrics.peak_g_main)
        .bind(7, outcome.metrics.hic15_floor)
        .bind(8, outcome.metrics.hic36_floor)
        .bind(9, outcome.metrics.peak_g_floor)
        .bind(10, outcome.metrics.thac)
        .bind(11, outcome.metrics.throw_distance_m)
        .bind(12, outcome.simulated_s)
        .bind(13, outcome.cpu_s)
        .bind(14, outcome.result_json)
        .bind(15, outcome.worker);
    insert_result.step();
    insert_result.reset();
    finish.bind(1, outcome.worker).bind(2, outcome.job_id).bind(3, outcome.case_index);
    finish.step();
    finish.reset();
    ++recorded;
    if (std::find(touched_jobs.begin(), touched_jobs.end(), outcome.job_id) == touched_jobs.end())
      touched_jobs.push_back(outcome.job_id);
  }
  for (const std::int64_t job_id : touched_jobs) refresh_state(job_id);
  transaction.commit();
  return recorded;
}

void Store::refresh_state(std::int64_t job_id) {
  Statement update(db_,
                   "UPDATE jobs SET state = 'done' WHERE id = ? AND state = 'running' AND NOT "
                   "EXISTS (SELECT 1 FROM cases WHERE job_id = ? AND state != 'done')");
  update.bind(1, job_id).bind(2, job_id);
  update.step();
}

std::vector<PendingCase> Store::pending_cases(std::int64_t job_id) const {
  Statement select(db_,
                   "SELECT case_index, key, parameters_json, attempt FROM cases WHERE job_id = ? "
                   "AND state != 'done' ORDER BY case_index");
  select.bind(1, job_id);
  std::vector<PendingCase> pending;
  while (select.step())
    pending.push_back({select.integer(0), select.text(1), select.text(2), select.integer(3)});
  return pending;
}

JobSummary Store::summary(std::int64_t job_id) const {
  Statement select(db_,
                   "SELECT j.id, j.name, j.scenario, j.state, j.reused, j.swept_json, "
                   "(SELECT COUNT(*) FROM cases WHERE job_id = j.id), "
                   "(SELECT COUNT(*) FROM cases c JOIN results r ON r.key = c.key WHERE c.job_id "
                   "= j.id AND c.state = 'done' AND r.status = 'ok'), "
                   "(SELECT COUNT(*) FROM cases c JOIN results r ON r.key = c.key WHERE c.job_id "
                   "= j.id AND c.state = 'done' AND r.status != 'ok') "
                   "FROM jobs j WHERE j.id = ?");
  select.bind(1, job_id);
  if (!select.step()) throw StoreError(fmt::format("store: no job {}", job_id));
  JobSummary job;
  job.id = select.integer(0);
  job.name = select.text(1);
  job.scenario = select.text(2);
  job.state = select.text(3);
  job.reused = select.integer(4);
  job.swept = nlohmann::json::parse(select.text(5)).get<std::vector<std::string>>();
  job.cases = select.integer(6);
  job.done = select.integer(7);
  job.failed = select.integer(8);
  return job;
}

std::vector<JobSummary> Store::unfinished_jobs() const {
  std::vector<JobSummary> unfinished;
  for (const auto& job : jobs()) {
    if (job.state == "running") unfinished.push_back(job);
  }
  return unfinished;
}

std::vector<JobSummary> Store::jobs() const {
  Statement select(db_, "SELECT id FROM jobs ORDER BY id");
  std::vector<std::int64_t> ids;
  while (select.step()) ids.push_back(select.integer(0));
  std::vector<JobSummary> all;
  all.reserve(ids.size());
  for (const std::int64_t id : ids) all.push_back(summary(id));
  return all;
}

std::optional<JobSummary> Store::job(const std::string& name_or_id) const {
  Statement select(db_, "SELECT id FROM jobs WHERE name = ? OR CAST(id AS TEXT) = ?");
  select.bind(1, name_or_id).bind(2, name_or_id);
  if (!select.step()) return std::nullopt;
  return summary(select.integer(0));
}

std::vector<CaseRow> Store::rows(std::int64_t job_id) const {
  Statement select(db_,
                   "SELECT j.name, c.case_index, c.state, c.parameters_json, r.status, r.message, "
                   "r.hic15_main, r.hic36_main, r.peak_g_main, r.hic15_floor, r.hic36_floor, "
                   "r.peak_g_floor, r.thac, r.throw_distance_m, r.cpu_s, c.worker, c.attempt, "
                   "r.result_json FROM cases c JOIN jobs j "
                   "ON j.id = c.job_id LEFT JOIN results r ON r.key = c.key WHERE c.job_id = ? "
                   "ORDER BY c.case_index");
  select.bind(1, job_id);
  std::vector<CaseRow> rows;
  while (select.step()) {
    CaseRow row;
    row.job = select.text(0);
    row.case_index = select.integer(1);
    const std::string state = select.text(2);
    row.parameters_json = select.text(3);
    row.status = state == "done" ? select.text(4) : state;
    row.message = select.text(5);
    CaseMetrics& metrics = row.metrics;
    metrics.hic15_main = select.real(6);
    metrics.hic36_main = select.real(7);
    metrics.peak_g_main = select.real(8);
    metrics.hic15_floor = select.real(9);
    metrics.hic36_floor = select.real(10);
    metrics.peak_g_floor = select.real(11);
    metrics.thac = select.real(12);
    metrics.throw_distance_m = select.real(13);
    row.cpu_s = select.real(14).value_or(0.0);
    row.worker = select.text(15);
    row.attempt = select.integer(16);
    row.result_json = select.text(17);
    rows.push_back(std::move(row));
  }
  return rows;
}

void Store::reopen(std::int64_t job_id) {
  Statement update(db_, "UPDATE jobs SET state = 'running' WHERE id = ? AND state = 'cancelled'");
  update.bind(1, job_id);
  update.step();
  refresh_state(job_id);
}

void Store::cancel(std::int64_t job_id) {
  Statement update(db_, "UPDATE jobs SET state = 'cancelled' WHERE id = ? AND state = 'running'");
  update.bind(1, job_id);
  update.step();
}

}  // namespace crashsweep::store
