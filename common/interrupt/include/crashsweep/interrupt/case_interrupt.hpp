#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

namespace crashsweep::interrupt {

/// A case was stopped from outside its physics: it ran past its time limit, or it was stopped on
/// request (its job cancelled, its attempt superseded). what() says which ("ran past 2 s");
/// CaseControl::stop_reason() tells a requested stop from the limit.
class CaseInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How one running case may be stopped: a time limit (wall time since construction) and a stop
/// another thread may request. The case's step loops call check() (through interrupt::check()
/// while a Scope is installed), a cooperative check between steps: an atomic load and a clock
/// read, never inside a solver's callback.
class CaseControl {
 public:
  /// `limit_s`: the longest the case may run, in s of wall time from now; 0 or less: no limit.
  explicit CaseControl(double limit_s = 0.0);

  /// Asks the case to stop at its next check, saying `reason`; from any thread. The first
  /// reason given is kept.
  void stop(const std::string& reason);

  /// Throws CaseInterrupted if a stop was asked for (with its reason) or the time limit has
  /// passed (the reason "ran past N s").
  void check() const;

  /// The reason of a requested stop, if one was asked for.
  [[nodiscard]] std::optional<std::string> stop_reason() const;

 private:
  std::chrono::steady_clock::time_point deadline_;
  bool limited_ = false;
  double limit_s_ = 0.0;
  std::atomic<bool> stopped_{false};
  mutable std::mutex mutex_;  // guards reason_
  std::string reason_;
};

/// Installs `control` as the calling thread's current case for the scope's life (the runner
/// does, around one case); nested scopes restore the outer one.
class Scope {
 public:
  explicit Scope(const CaseControl* control);
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  const CaseControl* outer_;
};

/// The step loops' check: the calling thread's current CaseControl::check(), or nothing if no
/// Scope is installed (a library caller, a test). Throws CaseInterrupted.
void check();

}  // namespace crashsweep::interrupt
