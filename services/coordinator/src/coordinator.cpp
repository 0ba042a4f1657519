#include "coordinator.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <crashsweep/datafile/toml_fields.hpp>
#include <crashsweep/service/known_names.hpp>
#include <crashsweep/service/model_version.hpp>
#include <crashsweep/study/job_file.hpp>

namespace crashsweep::coordinator {
namespace {

using transport::Channel;

// waitset tokens
constexpr dds_attach_t kSubmit = 1;
constexpr dds_attach_t kWorker = 2;
constexpr dds_attach_t kResult = 3;
constexpr dds_attach_t kControl = 4;

// how often a running job's progress goes out
constexpr auto kProgressInterval = std::chrono::milliseconds(250);

double seconds(Clock::duration duration) { return std::chrono::duration<double>(duration).count(); }

store::CaseMetrics metrics_of(const service::Result& result) {
  store::CaseMetrics metrics;
  for (const auto& [name, value] : result.metrics) {
    for (const auto& column : store::kMetricColumns) {
      if (name == column.name) metrics.*column.field = value;
    }
  }
  return metrics;
}

}  // namespace

Coordinator::Coordinator(const CoordinatorOptions& options)
    : options_(options),
      store_(options.store),
      model_version_(service::model_version()),
      known_names_(service::known_names()),
      participant_(options.domain),
      submit_topic_(participant_, Channel::kJobSubmit),
      status_topic_(participant_, Channel::kJobStatus),
      worker_topic_(participant_, Channel::kWorkerStatus),
      assignment_topic_(participant_, Channel::kCaseAssignment),
      result_topic_(participant_, Channel::kCaseResult),
      control_topic_(participant_, Channel::kJobControl),
      submit_reader_(participant_, submit_topic_),
      status_writer_(participant_, status_topic_),
      worker_reader_(participant_, worker_topic_),
      assignment_writer_(participant_, assignment_topic_),
      result_reader_(participant_, result_topic_),
      control_reader_(participant_, control_topic_),
      waitset_(participant_) {
  waitset_.attach(submit_reader_, kSubmit);
  waitset_.attach(worker_reader_, kWorker);
  waitset_.attach(result_reader_, kResult);
  waitset_.attach(control_reader_, kControl);
}

void Coordinator::run(const std::atomic<bool>& stop) {
  spdlog::info("coordinator on store {}, model {}, lease {:.0f} s", options_.store.string(),
               model_version_, options_.lease_s);
  resume_unfinished();
  while (!stop.load()) {
    // wake on any message; the timeout bounds lease checks, progress and a stop request
    const auto ready = waitset_.wait(DDS_MSECS(200));
    for (const dds_attach_t token : ready) {
      if (token == kSubmit) take_submissions();
      if (token == kWorker) take_worker_status();
      if (token == kResult) take_results();
      if (token == kControl) take_controls();
    }
    expire_leases();
    flush_results();
    assign();
    publish_progress();
  }
  flush_results();
  spdlog::info("coordinator stopping; {} job(s) unfinished stay in the store", jobs_.size());
}

void Coordinator::resume_unfinished() {
  for (const auto& summary : store_.unfinished_jobs()) {
    const ActiveJob& job = activate(summary, "");
    spdlog::info("resuming job {} ({}): {} of {} cases to run", job.name, job.id, job.cases.size(),
                 job.total);
  }
}

Coordinator::ActiveJob& Coordinator::activate(const store::JobSummary& summary,
                                              const std::string& submission) {
  ActiveJob& job = jobs_[summary.name];
  job.id = summary.id;
  job.name = summary.name;
  job.scenario = summary.scenario;
  job.submission = submission;
  job.total = static_cast<std::uint32_t>(summary.cases);
  job.done = static_cast<std::uint32_t>(summary.done);
  job.failed = static_cast<std::uint32_t>(summary.failed);
  job.reused = static_cast<std::uint32_t>(summary.reused);
  job.started = Clock::now();
  for (const auto& pending : store_.pending_cases(summary.id)) {
    CaseEntry entry;
    entry.parameters = store::parse_parameters(pending.parameters_json);
    entry.key = pending.key;
    entry.attempt = static_cast<std::uint32_t>(pending.attempt);
    job.cases.emplace(pending.case_index, std::move(entry));
    job.queue.push_back(pending.case_index);
  }
  if (std::find(job_order_.begin(), job_order_.end(), job.name) == job_order_.end())
    job_order_.push_back(job.name);
  job.changed = true;
  return job;
}

void Coordinator::take_submissions() {
  std::vector<service::Submission> submissions;
  submit_reader_.take(
      [&](const void* sample) { submissions.push_back(service::submission_from(sample)); });
  for (const auto& submission : submissions) {
    const std::string origin =
        submission.source_path.empty() ? submission.name : submission.source_path;
    const auto reject = [&](const std::string& why) {
      spdlog::warn("job {} from {} rejected: {}", submission.name, submission.submitter, why);
      service::Progress progress;
      progress.job = submission.id;  // its own key: the job of that name, if any, is untouched
      progress.name = submission.name;
      progress.submission = submission.id;
      progress.state = service::JobState::kRejected;
      progress.message = why;
      service::write(status_writer_, progress);
    };
    try {
      const study::Job parsed = study::parse_job(submission.spec_toml, origin, known_names_);
      store::JobSummary summary = store_.create_job(parsed, model_version_);
      if (summary.state == "cancelled") {
        // submitted again after a cancel: the cases not yet run are wanted after all
        store_.reopen(summary.id);
        summary = *store_.job(summary.name);
      }
      if (const auto active = jobs_.find(summary.name); active != jobs_.end()) {
        active->second.submission = submission.id;
        active->second.changed = true;
        spdlog::info("job {} submitted again; it is running", summary.name);
        continue;
      }
      ActiveJob& job = activate(summary, submission.id);
      spdlog::info("job {} ({}) accepted: {} cases, {} reused from the store, {} to run", job.name,
                   job.id, job.total, job.reused, job.cases.size());
      if (job.cases.empty()) {
        // a rerun of a finished job, or a sweep the store holds entirely: nothing to compute
        publish(job, service::JobState::kCompleted,
                fmt::format("{} cases: {} ok, {} failed, all of them already in the store",
                            job.total, job.done, job.failed));
        std::erase(job_order_, job.name);
        jobs_.erase(job.name);
      }
    } catch (const datafile::DataFileError& error) {
      reject(error.what());
    } catch (const std::invalid_argument& error) {
      reject(fmt::format("{}: {}", origin, error.what()));
    } catch (const store::StoreError& error) {
      reject(error.what());
    }
  }
}

void Coordinator::take_worker_status() {
  std::vector<std::string> lost;
  worker_reader_.take_with_info([&](const void* sample, const dds_sample_info_t& info) {
    if (!info.valid_data) {
      // liveliness lost or the worker gone: only the key is set
      if (info.instance_state != DDS_IST_ALIVE) lost.push_back(service::worker_key_from(sample));
      return;
    }
    service::WorkerInfo status = service::worker_from(sample);
    auto [entry, added] = workers_.try_emplace(status.id);
    KnownWorker& worker = entry->second;
    if (added || !worker.alive || !worker.identified) {
      try {
        worker.participant = worker_reader_.writer_participant(info.publication_handle);
        worker.identified = true;
      } catch (const transport::TransportError&) {
        worker.identified = false;
        return;  // its writer is not matched (any more); its next announcement tries again
      }
      if (status.model_version != model_version_)
        spdlog::warn("worker {} runs model {}, not {}: it gets no cases", status.id,
                     status.model_version, model_version_);
      else
        spdlog::info("worker {} joined with {} slot(s)", status.id, status.slots);
      worker.in_flight = 0;
      worker.reachable = false;
    }
    worker.alive = true;
    worker.info = std::move(status);
  });
  for (const auto& id : lost) lose_worker(id, "lost liveliness");
}

void Coordinator::lose_worker(const std::string& id, const char* why) {
  const auto found = workers_.find(id);
  if (found == workers_.end() || !found->second.alive) return;
  found->second.alive = false;
  found->second.reachable = false;
  found->second.in_flight = 0;
  std::size_t requeued = 0;
  for (auto& [name, job] : jobs_) {
    std::vector<std::int64_t> theirs;
    for (const auto& [index, flight] : job.flights) {
      if (flight.worker == id) theirs.push_back(index);
    }
    for (const std::int64_t index : theirs) requeue(job, index, why);
    requeued += theirs.size();
  }
  spdlog::warn("worker {} {}: {} case(s) back in the queue", id, why, requeued);
}

void Coordinator::requeue(ActiveJob& job, std::int64_t case_index, const char* why) {
  const auto flight = job.flights.find(case_index);
  if (flight == job.flights.end()) return;
  if (const auto worker = workers_.find(flight->second.worker);
      worker != workers_.end() && worker->second.in_flight > 0)
    --worker->second.in_flight;
  spdlog::info("job {} case {} (attempt {} on {}) re-queued: {}", job.name, case_index,
               flight->second.attempt, flight->second.worker, why);
  job.flights.erase(flight);
  // ahead of the rest: it has waited longest
  job.queue.push_front(case_index);
  ++job.reassigned;
  job.changed = true;
}

void Coordinator::take_results() {
  result_reader_.take([&](const void* sample) {
    service::Result result = service::result_from(sample);
    const auto found = jobs_.find(result.job);
    if (found == jobs_.end()) return;  // a job finished or cancelled already
    ActiveJob& job = found->second;
    const auto flight = job.flights.find(result.case_index);
    if (flight == job.flights.end() || flight->second.attempt != result.attempt ||
        flight->second.worker != result.worker) {
      // a superseded attempt reporting late (or a duplicate): the current attempt counts
      ++job.ignored;
      spdlog::info("job {} case {}: late result of attempt {} from {} ignored", job.name,
                   result.case_index, result.attempt, result.worker);
      return;
    }
    if (const auto worker = workers_.find(result.worker);
        worker != workers_.end() && worker->second.in_flight > 0)
      --worker->second.in_flight;
    job.flights.erase(flight);
    job.cases.erase(result.case_index);
    if (result.status == "ok")
      ++job.done;
    else
      ++job.failed;
    ++job.finished_here;
    job.changed = true;

    store::CaseOutcome outcome;
    outcome.job_id = job.id;
    outcome.case_index = result.case_index;
    outcome.attempt = result.attempt;
    outcome.worker = result.worker;
    outcome.status = result.status;
    outcome.message = result.message;
    outcome.metrics = metrics_of(result);
    outcome.simulated_s = result.simulated_s;
    outcome.cpu_s = result.cpu_s;
    outcome.result_json = std::move(result.result_json);
    batch_.push_back(std::move(outcome));
  });
}

void Coordinator::take_controls() {
  std::vector<service::Control> controls;
  control_reader_.take(
      [&](const void* sample) { controls.push_back(service::control_from(sample)); });
  for (const auto& control : controls) {
    const auto summary = store_.job(control.job);
    if (!summary) {
      spdlog::warn("cancel of unknown job {}", control.job);
      continue;
    }
    flush_results();
    store_.cancel(summary->id);
    const auto found = jobs_.find(summary->name);
    if (found == jobs_.end()) continue;
    ActiveJob& job = found->second;
    for (const auto& [index, flight] : job.flights) {
      if (const auto worker = workers_.find(flight.worker);
          worker != workers_.end() && worker->second.in_flight > 0)
        --worker->second.in_flight;
    }
    spdlog::info("job {} cancelled: {} case(s) not run", job.name, job.cases.size());
    publish(job, service::JobState::kCancelled,
            fmt::format("cancelled with {} case(s) not run", job.cases.size()));
    std::erase(job_order_, job.name);
    jobs_.erase(found);
  }
}

void Coordinator::expire_leases() {
  const auto now = Clock::now();
  for (auto& [name, job] : jobs_) {
    std::vector<std::int64_t> expired;
    for (const auto& [index, flight] : job.flights) {
      if (flight.deadline < now) expired.push_back(index);
    }
    for (const std::int64_t index : expired) requeue(job, index, "lease expired");
  }
}

void Coordinator::flush_results() {
  if (batch_.empty()) return;
  // one transaction for everything that arrived in this wake-up
  store_.record_outcomes(batch_);
  batch_.clear();
  std::vector<std::string> finished;
  for (auto& [name, job] : jobs_) {
    if (job.cases.empty()) finished.push_back(name);
  }
  for (const auto& name : finished) {
    const ActiveJob& job = jobs_.at(name);
    const std::string summary = fmt::format(
        "{} cases: {} ok, {} failed, {} reused; {} re-assigned, {} late result(s) ignored",
        job.total, job.done, job.failed, job.reused, job.reassigned, job.ignored);
    spdlog::info("job {} completed: {}", name, summary);
    publish(job, service::JobState::kCompleted, summary);
    std::erase(job_order_, name);
    jobs_.erase(name);
  }
}

void Coordinator::assign() {
  const bool waiting = std::any_of(jobs_.begin(), jobs_.end(),
                                   [](const auto& entry) { return !entry.second.queue.empty(); });
  if (!waiting) return;
  // a worker gets cases only once its reader is matched to our writer: a sample written before
  // that would be lost to it (the lease would catch it, late). Matched, it stays so until it
  // goes, so the writer's matches are looked up only while some worker still waits for one.
  const auto candidate = [this](const KnownWorker& worker) {
    return worker.alive && worker.identified && worker.info.model_version == model_version_;
  };
  if (std::any_of(workers_.begin(), workers_.end(), [&](const auto& entry) {
        return candidate(entry.second) && !entry.second.reachable;
      })) {
    const auto matched = assignment_writer_.reader_participants();
    for (auto& [id, worker] : workers_) {
      if (candidate(worker) && !worker.reachable)
        worker.reachable =
            std::find(matched.begin(), matched.end(), worker.participant) != matched.end();
    }
  }
  std::vector<KnownWorker*> eligible;
  for (auto& [id, worker] : workers_) {
    if (candidate(worker) && worker.reachable) eligible.push_back(&worker);
  }
  std::vector<store::Handout> handouts;
  std::vector<service::Assignment> assignments;
  const auto now = Clock::now();
  const auto lease =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.lease_s));
  // one case per worker per round, so a sweep spreads evenly; each worker holds its slots and one
  // case more, so a slot never waits for the round trip to the coordinator
  for (bool handed = true; handed;) {
    handed = false;
    for (KnownWorker* worker : eligible) {
      if (worker->in_flight >= worker->info.slots + 1) continue;
      ActiveJob* job = nullptr;
      for (const auto& name : job_order_) {
        if (!jobs_.at(name).queue.empty()) {
          job = &jobs_.at(name);
          break;
        }
      }
      if (job == nullptr) break;
      const std::int64_t index = job->queue.front();
      job->queue.pop_front();
      CaseEntry& entry = job->cases.at(index);
      ++entry.attempt;
      job->flights[index] = Flight{worker->info.id, entry.attempt, now + lease};
      ++worker->in_flight;
      job->changed = true;
      handouts.push_back({job->id, index, worker->info.id, entry.attempt});
      service::Assignment assignment;
      assignment.job = job->name;
      assignment.case_index = static_cast<std::uint32_t>(index);
      assignment.worker = worker->info.id;
      assignment.attempt = entry.attempt;
      assignment.scenario = job->scenario;
      assignment.case_key = entry.key;
      assignment.lease_s = options_.lease_s;
      assignment.parameters = entry.parameters;
      assignments.push_back(std::move(assignment));
      handed = true;
    }
  }
  if (handouts.empty()) return;
  store_.mark_running(handouts);
  for (const auto& assignment : assignments) service::write(assignment_writer_, assignment);
}

void Coordinator::publish(const ActiveJob& job, service::JobState state,
                          const std::string& message) {
  service::Progress progress;
  progress.job = job.name;
  progress.name = job.name;
  progress.submission = job.submission;
  progress.state = state;
  progress.total = job.total;
  progress.done = job.done;
  progress.failed = job.failed;
  progress.running = static_cast<std::uint32_t>(job.flights.size());
  progress.reused = job.reused;
  const double elapsed = seconds(Clock::now() - job.started);
  progress.cases_per_second = elapsed > 0.0 ? job.finished_here / elapsed : 0.0;
  const auto remaining = static_cast<double>(job.cases.size());
  progress.eta_s = progress.cases_per_second > 0.0 ? remaining / progress.cases_per_second : -1.0;
  progress.message = message;
  service::write(status_writer_, progress);
}

void Coordinator::publish_progress() {
  const auto now = Clock::now();
  for (auto& [name, job] : jobs_) {
    if (!job.changed || now - job.published < kProgressInterval) continue;
    publish(job, service::JobState::kRunning, "");
    job.published = now;
    job.changed = false;
  }
}

}  // namespace crashsweep::coordinator
