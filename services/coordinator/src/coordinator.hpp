#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <crashsweep/service/messages.hpp>
#include <crashsweep/store/store.hpp>
#include <crashsweep/study/job_file.hpp>
#include <crashsweep/transport/dds.hpp>

namespace crashsweep::coordinator {

using Clock = std::chrono::steady_clock;

struct CoordinatorOptions {
  dds_domainid_t domain = 0;
  std::filesystem::path store = "crashsweep.db";
  double lease_s = 60.0;  ///< a case not reported within this is assigned again
};

/// The coordinator (DESIGN 3.3): accepts jobs from JobSubmit, expands them into the store, hands
/// cases to workers with free slots (only workers of its own model version, and only once the
/// worker's reader is matched, so no assignment is written into the void), re-assigns the cases
/// of a worker that loses liveliness or misses a lease, ignores results of superseded attempts,
/// writes results in one transaction per wake-up and publishes each job's progress on JobStatus.
/// The store is the truth: started on a store with unfinished jobs, it resumes them.
class Coordinator {
 public:
  /// Opens the store and DDS. Throws store::StoreError or transport::TransportError.
  explicit Coordinator(const CoordinatorOptions& options);

  /// Serves until `stop` turns true (checked at least every 200 ms).
  void run(const std::atomic<bool>& stop);

 private:
  struct Flight {
    std::string worker;
    std::uint32_t attempt = 0;
    Clock::time_point deadline;
  };
  struct CaseEntry {
    study::CaseParameters parameters;
    std::string key;
    std::uint32_t attempt = 0;  // hand-outs so far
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
    transport::ParticipantGuid participant{};
    bool identified = false;  // participant known (looked up from its writer)
    bool reachable = false;   // its assignment reader is matched to our writer
    bool alive = true;
    std::uint32_t in_flight = 0;
  };

  void resume_unfinished();
  ActiveJob& activate(const store::JobSummary& summary, const std::string& submission);
  void take_submissions();
  void take_worker_status();
  void take_results();
  void take_controls();
  void expire_leases();
  void flush_results();
  void assign();
  /// Publishes the progress of every job that changed, at most every 250 ms each.
  void publish_progress();
  void publish(const ActiveJob& job, service::JobState state, const std::string& message);
  void requeue(ActiveJob& job, std::int64_t case_index, const char* why);
  void lose_worker(const std::string& id, const char* why);

  CoordinatorOptions options_;
  store::Store store_;
  std::string model_version_;
  study::KnownNames known_names_;  // what job files are checked against (the vehicles here)
  transport::Participant participant_;
  transport::Topic submit_topic_;
  transport::Topic status_topic_;
  transport::Topic worker_topic_;
  transport::Topic assignment_topic_;
  transport::Topic result_topic_;
  transport::Topic control_topic_;
  transport::Reader submit_reader_;
  transport::Writer status_writer_;
  transport::Reader worker_reader_;
  transport::Writer assignment_writer_;
  transport::Reader result_reader_;
  transport::Reader control_reader_;
  transport::WaitSet waitset_;

  std::map<std::string, ActiveJob> jobs_;  // by name, in the order the map keeps
  std::vector<std::string> job_order_;     // first submitted first served
  std::map<std::string, KnownWorker> workers_;
  std::vector<store::CaseOutcome> batch_;
};

}  // namespace crashsweep::coordinator
