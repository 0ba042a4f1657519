#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <string_view>

namespace crashsweep::service {

/// Where a sample comes from and its place in what its writer wrote; every sample carries one
/// and, under a pool secret, its tag covers it.
struct Stamp {
  std::string origin;  ///< the writing process's incarnation: "HOST:PID:RANDOM", new at start
  std::uint64_t sequence = 0;  ///< that process's count of samples written, from 1
  std::int64_t sent_ns = 0;    ///< the writer's wall clock at the write, ns since 1970
};

/// The stamp of the next sample this process writes (thread-safe): its origin, the next number
/// of its one sequence (shared by every topic it writes) and the wall clock now.
Stamp next_stamp();

/// The wall clock in ns since 1970 (what Stamp::sent_ns holds).
std::int64_t wall_clock_ns();

/// A reader's memory of the stamps it has taken, so that a sample is taken at most once and
/// never from long ago: what stops a captured, validly tagged sample being replayed (only under
/// a pool secret: in an open pool anyone may write anything). Not thread-safe: one per reader.
///
/// kWork (CaseAssignment, CaseResult, WorkerStatus): a sample is refused if it is older than
/// max_age by its stamp (or as far in the future: clocks of the pool must agree to within it),
/// or if its origin's sequence number was taken before or lies more than kWindow numbers behind
/// the highest taken (samples of one writer may arrive a little out of order across
/// instances). An origin not heard from for twice max_age is forgotten: its samples are too old
/// by then.
///
/// kRequest (JobSubmit, JobControl): as kWork, and a sample is also refused if its origin has
/// written a newer sample of the same instance that was taken: a cli writes a submission again
/// when no answer comes, and the one the coordinator never took cannot be replayed after it.
///
/// kHistory (JobStatus, whose transient-local history is old by design): no age limit; a
/// sample is refused if its origin has written a newer or the same sample of that instance
/// (job) before.
class ReplayGuard {
 public:
  enum class Mode { kWork, kRequest, kHistory };
  static constexpr std::uint64_t kWindow = 4096;
  static constexpr std::chrono::seconds kDefaultMaxAge{60};

  explicit ReplayGuard(Mode mode = Mode::kWork, std::chrono::nanoseconds max_age = kDefaultMaxAge)
      : mode_(mode), max_age_ns_(max_age.count()) {}

  /// True (and the stamp remembered) if the sample may be taken; false if it is a replay or
  /// too old. `instance` names the sample's instance (its key fields), for kRequest and
  /// kHistory; `now_ns` is the reader's wall clock (wall_clock_ns()).
  bool accept(const Stamp& stamp, std::string_view instance, std::int64_t now_ns);

 private:
  struct Seen {
    std::uint64_t highest = 0;
    std::set<std::uint64_t> taken;                                // within kWindow of highest
    std::map<std::string, std::uint64_t, std::less<>> instances;  // newest taken of each
    std::int64_t last_heard_ns = 0;
  };
  void forget_old(std::int64_t now_ns);

  Mode mode_;
  std::int64_t max_age_ns_;
  std::map<std::string, Seen, std::less<>> origins_;
  std::int64_t next_forget_ns_ = 0;
};

}  // namespace crashsweep::service
