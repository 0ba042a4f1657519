#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace crashsweep::coordinator {

/// What the coordinator says of the samples it drops for a missing or wrong tag (the pool
/// secret): each kind (its message) at once the first time, then how many more at most once
/// every `interval`, so that a flood of forged samples cannot flood the log. At most kMaxKinds
/// kinds are told apart; past them every new message counts under one kind of its own.
class DropLog {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kMaxKinds = 1000;

  explicit DropLog(Clock::duration interval = std::chrono::seconds(10)) : interval_(interval) {}

  /// A sample dropped for `what` at `now`: returns the line logged (at warn), if one is.
  std::optional<std::string> dropped(const std::string& what, Clock::time_point now);

 private:
  struct Kind {
    std::uint64_t unsaid = 0;
    Clock::time_point said;
  };
  Clock::duration interval_;
  std::map<std::string, Kind> kinds_;
};

}  // namespace crashsweep::coordinator
