#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <crashsweep/service/messages.hpp>
#include <crashsweep/transport/dds.hpp>

namespace crashsweep::worker {

struct WorkerOptions {
  dds_domainid_t domain = 0;
  unsigned slots = 1;  ///< cases run at once, one thread each
  std::string id;      ///< empty: HOST:PID
};

/// A worker of the pool (DESIGN 3.3): announces itself and its free slots on WorkerStatus,
/// takes the CaseAssignments addressed to it, runs each on a slot thread of its own and
/// publishes a CaseResult for every case it starts, whatever the case does. Setup in the
/// constructor (throws transport::TransportError if DDS cannot be reached), the loop in run(),
/// teardown in the destructor.
class Worker {
 public:
  explicit Worker(const WorkerOptions& options);
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  /// Serves until `stop` turns true (checked at least every 200 ms); running cases finish and
  /// are reported, queued ones are dropped (the coordinator's lease gives them to others).
  void run(const std::atomic<bool>& stop);

  [[nodiscard]] const std::string& id() const { return info_.id; }

 private:
  void serve_slot();
  void take_assignments();
  void announce();

  service::WorkerInfo info_;
  transport::Participant participant_;
  transport::Topic status_topic_;
  transport::Topic assignment_topic_;
  transport::Topic result_topic_;
  transport::Writer status_writer_;
  transport::Reader assignment_reader_;
  transport::Writer result_writer_;
  transport::WaitSet waitset_;

  std::mutex mutex_;  // guards the queue, the counts and the announcements
  std::condition_variable work_ready_;
  std::deque<service::Assignment> queue_;
  unsigned running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> slots_;
};

}  // namespace crashsweep::worker
