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

constexpr auto kReannounce = std::chrono::seconds(5);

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
  const auto busy = static_cast<std::uint32_t>(running_ + queue_.size());
  info_.free_slots = busy >= info_.slots ? 0 : info_.slots - busy;
  service::write(status_writer_, info_, key_);
}

void Worker::run(service::StopRequest& stop) {
  spdlog::info("worker {} serving with {} slot(s), model {}", info_.id, info_.slots,
               info_.model_version);
  const service::StopGuard wake_on_stop(stop, stop_guard_);
  auto announced = std::chrono::steady_clock::now();
  while (!stop.requested()) {
    // asleep until an assignment, the stop guard or the next announcement is due
    const auto due = announced + kReannounce - std::chrono::steady_clock::now();
    const auto ready = waitset_.wait(std::max<dds_duration_t>(
        0, std::chrono::duration_cast<std::chrono::nanoseconds>(due).count()));
    if (std::find(ready.begin(), ready.end(), kAssignments) != ready.end()) take_assignments();
    // now and then, even idle: a coordinator that lost this worker (frozen, a network cut, a
    // restart) sees it alive again
    if (std::chrono::steady_clock::now() - announced >= kReannounce) {
      const std::lock_guard lock(mutex_);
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
      assignment = service::assignment_from(sample, key_);
    } catch (const service::UnauthenticSample& error) {
      // not from the pool's coordinator: never run
      spdlog::warn("worker {}: dropped: {}", info_.id, error.what());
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

void Worker::serve_slot() {
  for (;;) {
    service::Assignment assignment;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      assignment = std::move(queue_.front());
      queue_.pop_front();
      ++running_;
    }
    spdlog::debug("worker {}: {} case {} (attempt {}) started", info_.id, assignment.job,
                  assignment.case_index, assignment.attempt);
    const auto wall_start = std::chrono::steady_clock::now();
    runner::CaseRun run = runner::run_case(runner::Models::from_data_files(), assignment.scenario,
                                           assignment.parameters);
    service::Result result;
    result.job = assignment.job;
    result.case_index = assignment.case_index;
    result.worker = info_.id;
    result.attempt = assignment.attempt;
    result.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    result.outcome = std::move(run.outcome);
    if (result.outcome.status != study::CaseStatus::kOk)
      spdlog::warn("worker {}: {} case {} (attempt {}) {}: {}", info_.id, assignment.job,
                   assignment.case_index, assignment.attempt,
                   study::to_string(result.outcome.status), result.outcome.message);
    const std::lock_guard lock(mutex_);
    --running_;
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
