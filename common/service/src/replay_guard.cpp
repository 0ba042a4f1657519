#include <atomic>
#include <random>
#include <unistd.h>

#include <fmt/format.h>

#include <crashsweep/service/host.hpp>
#include <crashsweep/service/replay_guard.hpp>

namespace crashsweep::service {
namespace {

// this process's incarnation: a restarted process (even with its old pid) is another origin
const std::string& this_origin() {
  static const std::string origin = [] {
    std::random_device entropy;
    const std::uint64_t random =
        (static_cast<std::uint64_t>(entropy()) << 32U) ^ static_cast<std::uint64_t>(entropy());
    return fmt::format("{}:{}:{:016x}", host_name(), getpid(), random);
  }();
  return origin;
}

std::atomic<std::uint64_t> samples_written{0};

}  // namespace

std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Stamp next_stamp() {
  return Stamp{this_origin(), samples_written.fetch_add(1, std::memory_order_relaxed) + 1,
               wall_clock_ns()};
}

bool ReplayGuard::accept(const Stamp& stamp, std::string_view instance, std::int64_t now_ns) {
  if (stamp.origin.empty() || stamp.sequence == 0) return false;
  const bool windowed = mode_ != Mode::kHistory;
  if (windowed) {
    // too old, or from a clock too far ahead: a capture replayed later, or an earlier
    // incarnation
    const std::int64_t age_ns = now_ns - stamp.sent_ns;
    if (age_ns > max_age_ns_ || age_ns < -max_age_ns_) return false;
    forget_old(now_ns);
  }
  auto found = origins_.find(stamp.origin);
  if (found == origins_.end()) found = origins_.emplace(stamp.origin, Seen{}).first;
  Seen& seen = found->second;
  // an instance's samples of one writer: only a newer one than any taken
  const bool ordered = mode_ != Mode::kWork;
  const auto newest = ordered ? seen.instances.find(instance) : seen.instances.end();
  if (newest != seen.instances.end() && stamp.sequence <= newest->second) return false;
  if (windowed) {
    if (stamp.sequence + kWindow <= seen.highest) return false;
    if (!seen.taken.insert(stamp.sequence).second) return false;
    if (stamp.sequence > seen.highest) {
      seen.highest = stamp.sequence;
      // what has fallen out of the window is refused by the test above: no need to keep it
      seen.taken.erase(seen.taken.begin(),
                       seen.taken.lower_bound(seen.highest - std::min(seen.highest, kWindow)));
    }
  }
  if (ordered) {
    if (newest != seen.instances.end())
      newest->second = stamp.sequence;
    else
      seen.instances.emplace(std::string(instance), stamp.sequence);
  }
  seen.last_heard_ns = now_ns;
  return true;
}

void ReplayGuard::forget_old(std::int64_t now_ns) {
  if (now_ns < next_forget_ns_) return;
  next_forget_ns_ = now_ns + max_age_ns_;
  std::erase_if(origins_, [&](const auto& entry) {
    return now_ns - entry.second.last_heard_ns > 2 * max_age_ns_;
  });
}

}  // namespace crashsweep::service
