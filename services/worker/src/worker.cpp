#include "worker.hpp"

#include <algorithm>
#include <chrono>
#include <unistd.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <crashsweep/runner/run_case.hpp>
#include <crashsweep/service/host.hpp>
#include <crashsweep/service/model_version.hpp>

namespace crashsweep::worker {
namespace {

using transport::Channel;

// idle, now and then; holding cases, four times a lease (and at most this often)
constexpr auto kReannounce = std::chrono::seconds(5);
constexpr auto kFastestAnnounce = std::chrono::milliseconds(20);

// waitset tokens
constexpr dds_attach_t kAssignments = 1;
constexpr dds_attach_t kStop = 2;

std::string worker_id(const WorkerOptions& options) {
  return options.id.empty() ? fmt::format("{}:{}", service::host_name(), getpid()) : options.id;
}

}  // namespace

Worker::Worker(const WorkerOptions& options)
    : key_(options.key),
      participant_(options.domain),
      status_topic_(participant_, Channel::kWorkerStatus),
      assignment_topic_(participant_, Channel::kCaseAssignment),
      result_topic_(participant_, Channel::kCaseResult),
      status_writer_(participant_, status_topic_),
      // the coordinator writes each worker's cases into that worker's partition
      assignment_reader_(participant_, assignment_topic_,
                         service::assignment_partition(worker_id(options))),
      result_writer_(participant_, result_topic_),
      stop_guard_(participant_),
      waitset_(participant_) {
  info_.host = service::host_name();
  info_.pid = static_cast<std::int32_t>(getpid());
  info_.id = worker_id(options);
  info_.slots = options.slots;
  info_.free_slots = options.slots;
  info_.model_version = service::model_version();
  waitset_.attach(assignment_reader_, kAssignments);
  waitset_.attach(stop_guard_, kStop);
  for (unsigned i = 0; i < options.slots; ++i) slots_.emplace_back([this] { serve_slot(); });
  const std::lock_guard lock(mutex_);
  announce();
}

Worker::~Worker() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  work_ready_.notify_all();
  for (auto& slot : slots_) slot.join();
}

void Worker::announce() {
  // with mutex_ held: the free slots are those neither running nor spoken for by the queue
  const auto busy = static_cast<std::uint32_t>(running_.size() + queue_.size());
  info_.free_slots = busy >= info_.slots ? 0 : info_.slots - busy;
  // the cases held: what keeps their leases alive at the coordinator
  info_.cases.clear();
  for (const Running& running : running_)
    info_.cases.push_back(
        {running.assignment.job, running.assignment.case_index, running.assignment.attempt, true});
  for (const service::Assignment& queued : queue_)
    info_.cases.push_back({queued.job, queued.case_index, queued.attempt, false});
  service::write(status_writer_, info_, key_);
}

std::chrono::steady_clock::duration Worker::announce_interval() const {
  std::chrono::steady_clock::duration interval = kReannounce;
  const auto quarter_lease = [](const service::Assignment& assignment) {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(assignment.lease_s / 4.0));
  };
  for (const Running& running : running_)
    interval = std::min(interval, quarter_lease(running.assignment));
  for (const service::Assignment& queued : queue_)
    interval = std::min(interval, quarter_lease(queued));
  return std::max<std::chrono::steady_clock::duration>(interval, kFastestAnnounce);
}

void Worker::run(service::StopRequest& stop) {
  spdlog::info("worker {} serving with {} slot(s), model {}", info_.id, info_.slots,
               info_.model_version);
  const service::StopGuard wake_on_stop(stop, stop_guard_);
  auto announced = std::chrono::steady_clock::now();
  while (!stop.requested()) {
    // asleep until an assignment, the stop guard or the next announcement is due
    std::chrono::steady_clock::duration interval{};
    {
      const std::lock_guard lock(mutex_);
      interval = announce_interval();
    }
    const auto due = announced + interval - std::chrono::steady_clock::now();
    const auto ready = waitset_.wait(std::max<dds_duration_t>(
        0, std::chrono::duration_cast<std::chrono::nanoseconds>(due).count()));
    if (std::find(ready.begin(), ready.end(), kAssignments) != ready.end()) take_assignments();
    // now and then, even idle: a coordinator that lost this worker (frozen, a network cut, a
    // restart) sees it alive again; while it holds cases, often enough to keep their leases
    const std::lock_guard lock(mutex_);
    if (std::chrono::steady_clock::now() - announced >= announce_interval()) {
      announce();
      announced = std::chrono::steady_clock::now();
    }
  }
  spdlog::info(
      "worker {} stopping after {} case(s); {} assignment sample(s) received, {} not its own",
      info_.id, info_.completed, received_, not_mine_);
}

void Worker::take_assignments() {
  std::vector<service::Assignment> mine;
  assignment_reader_.take([&](const void* sample) {
    ++received_;
    service::Assignment assignment;
    try {
      assignment = service::assignment_from(sample, key_, &replay_);
    } catch (const service::UnauthenticSample& error) {
      // not from the pool's coordinator, or a replay of what it once wrote: never run
      spdlog::warn("worker {}: dropped: {}", info_.id, error.what());
      ++not_mine_;
      return;
    } catch (const std::invalid_argument& error) {
      // another build's sample: never run as something it is not
      spdlog::error("worker {}: an assignment that cannot be read was dropped: {}", info_.id,
                    error.what());
      ++not_mine_;
      return;
    }
    // the partition brings only this worker's; the name is checked all the same
    if (assignment.worker == info_.id)
      mine.push_back(std::move(assignment));
    else
      ++not_mine_;
  });
  if (mine.empty()) return;
  {
    const std::lock_guard lock(mutex_);
    for (auto& assignment : mine) {
      if (assignment.stop) {
        stop_attempt(assignment);
        continue;
      }
      // a newer attempt of a queued case (a restarted coordinator) replaces the older one
      std::erase_if(queue_, [&](const service::Assignment& queued) {
        return queued.job == assignment.job && queued.case_index == assignment.case_index;
      });
      queue_.push_back(std::move(assignment));
    }
    announce();
  }
  work_ready_.notify_all();
}

void Worker::stop_attempt(const service::Assignment& stop) {
  const auto same = [&](const service::Assignment& held) {
    return held.job == stop.job && held.case_index == stop.case_index &&
           held.attempt == stop.attempt;
  };
  if (std::erase_if(queue_, same) > 0) {
    spdlog::info("worker {}: {} case {} (attempt {}) dropped from the queue: {}", info_.id,
                 stop.job, stop.case_index, stop.attempt, stop.reason);
    return;
  }
  for (Running& running : running_) {
    if (!same(running.assignment)) continue;
    spdlog::info("worker {}: {} case {} (attempt {}) stopping: {}", info_.id, stop.job,
                 stop.case_index, stop.attempt, stop.reason);
    running.control->stop(stop.reason);
  }
}

void Worker::serve_slot() {
  for (;;) {
    std::list<Running>::iterator slot;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      // the time limit runs from the case's start on this slot
      auto control = std::make_shared<interrupt::CaseControl>(queue_.front().max_case_s);
      running_.push_back({std::move(queue_.front()), std::move(control)});
      queue_.pop_front();
      slot = std::prev(running_.end());
    }
    const service::Assignment& assignment = slot->assignment;
    spdlog::debug("worker {}: {} case {} (attempt {}) started", info_.id, assignment.job,
                  assignment.case_index, assignment.attempt);
    const auto wall_start = std::chrono::steady_clock::now();
    runner::RunOptions run_options;
    run_options.control = slot->control.get();
    runner::CaseRun run = runner::run_case(runner::Models::from_data_files(), assignment.scenario,
                                           assignment.parameters, run_options);
    service::Result result;
    result.job = assignment.job;
    result.case_index = assignment.case_index;
    result.worker = info_.id;
    result.attempt = assignment.attempt;
    result.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    result.outcome = std::move(run.outcome);
    const std::lock_guard lock(mutex_);
    const std::optional<std::string> stopped = slot->control->stop_reason();
    if (stopped) {
      // the coordinator does not want this attempt (any more): nothing to report
      spdlog::info("worker {}: {} case {} (attempt {}) stopped after {:.2f} s: {}", info_.id,
                   assignment.job, assignment.case_index, assignment.attempt, result.wall_s,
                   *stopped);
      running_.erase(slot);
      announce();
      continue;
    }
    if (result.outcome.status != study::CaseStatus::kOk)
      spdlog::warn("worker {}: {} case {} (attempt {}) {}: {}", info_.id, assignment.job,
                   assignment.case_index, assignment.attempt,
                   study::to_string(result.outcome.status), result.outcome.message);
    running_.erase(slot);
    ++info_.completed;
    try {
      service::write(result_writer_, result, key_);
      announce();
    } catch (const transport::TransportError& error) {
      // the coordinator's lease re-assigns what could not be reported
      spdlog::error("worker {}: cannot report {} case {}: {}", info_.id, result.job,
                    result.case_index, error.what());
    }
  }
}

}  // namespace crashsweep::worker
