#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <crashsweep/interrupt/case_interrupt.hpp>
#include <crashsweep/service/messages.hpp>
#include <crashsweep/service/stop_request.hpp>
#include <crashsweep/transport/dds.hpp>

namespace crashsweep::worker {

struct WorkerOptions {
  dds_domainid_t domain = 0;
  unsigned slots = 1;    ///< cases run at once, one thread each
  std::string id;        ///< empty: HOST:PID
  service::PoolKey key;  ///< the pool's secret: tags what it writes, checks what it reads
};

/// A worker of the pool (docs/architecture.md, "Topics"): announces itself, its free slots and
/// the cases it holds on WorkerStatus (at every change, and while it holds any at least four
/// times a lease, which keeps their leases alive however long they run), reads the
/// CaseAssignments of its own partition (only its own reach it), runs each on a slot thread of
/// its own and publishes a CaseResult for every case it starts, whatever the case does, unless
/// the coordinator told it to stop that attempt (a stop assignment: a queued case is dropped, a
/// running one interrupted at its next step). A case past its time limit (Assignment::
/// max_case_s) fails alone, "ran past N s", and the slot takes the next. Setup in the
/// constructor (throws transport::TransportError if DDS cannot be reached), the loop in run(),
/// teardown in the destructor.
class Worker {
 public:
  explicit Worker(const WorkerOptions& options);
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  /// Serves until `stop` is requested (its guard wakes the waitset); running cases finish and
  /// are reported, queued ones are dropped (the coordinator's lease gives them to others).
  void run(service::StopRequest& stop);

  [[nodiscard]] const std::string& id() const { return info_.id; }

 private:
  /// A case on a slot, with what stops it.
  struct Running {
    service::Assignment assignment;
    std::shared_ptr<interrupt::CaseControl> control;
  };

  void serve_slot();
  void take_assignments();
  /// Drops the queued attempt `stop` names, or stops it if it runs (with mutex_ held).
  void stop_attempt(const service::Assignment& stop);
  void announce();
  /// How long until the next announcement, with mutex_ held: often while cases are held, so
  /// their leases stay alive.
  [[nodiscard]] std::chrono::steady_clock::duration announce_interval() const;

  service::PoolKey key_;  // the pool's secret, or none
  service::WorkerInfo info_;
  transport::Participant participant_;
  transport::Topic status_topic_;
  transport::Topic assignment_topic_;
  transport::Topic result_topic_;
  transport::Writer status_writer_;
  transport::Reader assignment_reader_;
  transport::Writer result_writer_;
  transport::GuardCondition stop_guard_;
  transport::WaitSet waitset_;
  std::uint64_t received_ = 0;  // assignment samples taken (the waitset thread only)
  std::uint64_t not_mine_ = 0;  // of which named for another worker or not from the pool
  // under a secret, the assignments taken: a captured one replayed is refused
  service::ReplayGuard replay_;

  std::mutex mutex_;  // guards the queue, the counts and the announcements
  std::condition_variable work_ready_;
  std::deque<service::Assignment> queue_;
  std::list<Running> running_;  // one per busy slot
  bool stopping_ = false;
  std::vector<std::thread> slots_;
};

}  // namespace crashsweep::worker
