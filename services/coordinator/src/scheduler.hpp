#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <crashsweep/service/messages.hpp>
#include <crashsweep/store/store.hpp>

namespace crashsweep::coordinator {

using Clock = std::chrono::steady_clock;

struct SchedulerOptions {
  double lease_s = 60.0;  ///< a case not reported within this is handed out again
  /// A case whose worker is lost (its liveliness gone) this many times ends failed ("lost N
  /// workers while running this case") instead of going out again: a poison case that kills
  /// every worker that takes it does not take the whole pool down. A lease running out is no
  /// loss (the worker may only be slow) and does not count; the count starts again when a
  /// coordinator restarts.
  std::uint32_t max_attempts = 3;
  std::string model_version;  ///< only workers of this version get cases
  /// How often a running job's progress goes out at most.
  Clock::duration progress_interval = std::chrono::milliseconds(250);
};

/// What the coordinator is to do, in this order: record the results (one store transaction),
/// cancel the jobs in the store, mark the hand-outs running (one transaction), write the
/// assignments, publish the progress.
struct Decisions {
  std::vector<store::ResultRecord> records;
  std::vector<std::int64_t> cancelled_jobs;      ///< store job ids
  std::vector<store::Handout> handouts;          ///< one per assignment, in the same order
  std::vector<service::Assignment> assignments;  ///< each for its named worker
  std::vector<service::Progress> progress;
  [[nodiscard]] bool empty() const {
    return records.empty() && cancelled_jobs.empty() && handouts.empty() && progress.empty();
  }
};

/// The coordinator's decisions without DDS or SQL: events go in (a job submitted, a worker seen,
/// reachable or lost, a result, a cancel) and tick(now) gives out what to do (leases checked,
/// cases handed out, progress). The clock is the caller's. Cases go out one per worker per round
/// and round-robin between jobs, each worker holding its slots and one case more; a case whose
/// worker is lost or whose lease runs out goes back to the head of its job's queue with its
/// attempt counted, until its max_attempts-th loss fails it; a result is taken only from the
/// attempt and worker it was handed to.
class Scheduler {
 public:
  explicit Scheduler(SchedulerOptions options);

  /// A job accepted into the store (or found there at start, `submission` empty): its counts
  /// and the cases still to run. A job already active takes the new submission id only. A job
  /// with nothing to run completes at once.
  void job_submitted(const store::JobSummary& job, const std::vector<store::PendingCase>& pending,
                     const std::string& submission, Clock::time_point now);

  /// A worker announced itself (its id, slots and model version). A worker seen for the first
  /// time, or again after it was lost, starts with nothing in flight and unreachable.
  /// Returns true if it is new or back.
  bool worker_seen(const service::WorkerInfo& info);

  /// The worker's assignment reader is matched: cases may be written to it now.
  void worker_reachable(const std::string& id);

  /// The worker is gone (`why`: "lost liveliness", ...): its cases go back to the queues.
  void worker_lost(const std::string& id, const char* why);

  /// A worker's result. Taken if it is the current attempt from the worker it was handed to;
  /// otherwise counted as ignored (a superseded attempt reporting late, or a duplicate).
  void result(service::Result result);

  /// Cancels the job (by its stored summary): the store is told to cancel it, and, if it is
  /// active here, its cases are dropped and it is published cancelled.
  void cancel(const store::JobSummary& job);

  /// The store cannot be written (`reason` says why, and what is held), or can again (nothing):
  /// while it cannot, no case is handed out and every active job's progress carries the reason.
  void set_store_fault(std::optional<std::string> reason);

  /// Hand-outs the store could not mark running (their assignments were never written): their
  /// cases go back to the head of their queues as if never handed out, attempts as they were.
  void take_back(const std::vector<store::Handout>& handouts);

  /// Expires leases, hands out cases and publishes due progress; returns everything decided
  /// since the last tick.
  Decisions tick(Clock::time_point now);

  /// What was decided since the last tick, without handing anything out (at a stop).
  Decisions drain();

  /// When tick() next has something to do by the clock alone (a lease to expire, progress due),
  /// or nothing if only an event can change anything.
  [[nodiscard]] std::optional<Clock::time_point> next_deadline() const;

  /// Workers whose assignment reader is not yet known to be matched, though they could take
  /// cases (alive, of our model version).
  [[nodiscard]] std::vector<std::string> unreachable_workers() const;

  /// Jobs active here (for the log at stop).
  [[nodiscard]] std::size_t active_jobs() const { return jobs_.size(); }

  /// A job's counters while it is active (tests read them).
  struct JobCounts {
    std::uint32_t total = 0;
    std::uint32_t done = 0;
    std::uint32_t failed = 0;
    std::uint32_t queued = 0;
    std::uint32_t in_flight = 0;
    std::uint32_t reassigned = 0;
    std::uint32_t ignored = 0;
  };
  [[nodiscard]] std::optional<JobCounts> counts(const std::string& job) const;

 private:
  struct Flight {
    std::string worker;
    std::uint32_t attempt = 0;
    Clock::time_point deadline;
    std::uint64_t order = 0;  ///< hand-outs before it (which of a worker's cases came first)
  };
  struct CaseEntry {
    study::CaseParameters parameters;
    std::string key;
    std::uint32_t attempt = 0;  // hand-outs so far
    std::uint32_t losses = 0;   // hand-outs whose worker was lost (here, since the start)
  };
  struct ActiveJob {
    std::int64_t id = 0;
    std::string name;
    std::string scenario;
    std::string submission;
    std::map<std::int64_t, CaseEntry> cases;  // the unfinished ones
    std::deque<std::int64_t> queue;           // waiting for a worker
    std::map<std::int64_t, Flight> flights;   // handed out
    std::uint32_t total = 0;
    std::uint32_t done = 0;
    std::uint32_t failed = 0;
    std::uint32_t reused = 0;
    std::uint32_t finished_here = 0;  // for the rate
    std::uint32_t reassigned = 0;
    std::uint32_t ignored = 0;
    Clock::time_point started;
    Clock::time_point published;
    bool changed = true;
  };
  struct KnownWorker {
    service::WorkerInfo info;
    bool reachable = false;
    bool alive = true;
    std::uint32_t in_flight = 0;
  };

  void expire_leases(Clock::time_point now);
  void finish_jobs(Clock::time_point now);
  void assign(Clock::time_point now);
  void publish_progress(Clock::time_point now);
  void publish(const ActiveJob& job, service::JobState state, const std::string& message,
               Clock::time_point now);
  /// Puts a handed-out case back at the head of its queue; `worker_lost`: its worker is gone
  /// (counted against max_attempts), not only late.
  void requeue(ActiveJob& job, std::int64_t case_index, const char* why, bool worker_lost);
  void release(const std::string& worker);
  [[nodiscard]] bool candidate(const KnownWorker& worker) const;
  ActiveJob* next_job();

  SchedulerOptions options_;
  std::map<std::string, ActiveJob> jobs_;  // by name
  std::vector<std::string> job_order_;     // the round-robin of jobs, in submission order
  std::size_t next_job_ = 0;               // whose turn it is
  std::map<std::string, KnownWorker> workers_;
  Decisions decisions_;
  Clock::time_point now_{};
  std::optional<std::string> store_fault_;  ///< why the store cannot be written, if it cannot
  std::uint64_t handed_out_ = 0;            ///< hand-outs so far, of every job
};

}  // namespace crashsweep::coordinator
