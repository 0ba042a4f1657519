#pragma once

#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace crashsweep::process {

/// A program run as a child of this process: no terminal input, its output appended to a log
/// file, and `parent_death_signal` sent to it if this process dies first (PR_SET_PDEATHSIG), so
/// no service outlives whoever started it. It is stopped when this goes (see stop()).
class ChildProcess {
 public:
  /// Starts `arguments` (the program's path first). Throws std::runtime_error if it cannot fork.
  ChildProcess(const std::vector<std::string>& arguments, const std::filesystem::path& log,
               int parent_death_signal = SIGTERM);
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }
  /// True while it runs (false once it has exited, been reaped or stopped).
  [[nodiscard]] bool alive() const;
  /// Its exit code once it has exited by itself but is not yet reaped (128 + signal if killed);
  /// nothing while it runs or once reaped. Looks without reaping.
  [[nodiscard]] std::optional<int> exit_code() const;
  /// Sends `number` (nothing once it has been reaped).
  void signal(int number) const;
  /// Asks it to stop: SIGCONT (a frozen process could not act on the rest), then SIGTERM.
  void terminate() const;
  /// Waits for it to exit until `deadline`, then kills it with SIGKILL; reaps it. Waits on a
  /// pidfd, not by polling. Returns its exit code (128 + signal if killed).
  int finish_by(std::chrono::steady_clock::time_point deadline);
  /// terminate() and finish_by(now + grace).
  int stop(std::chrono::milliseconds grace = std::chrono::seconds(10));
  /// Kills it with SIGKILL at once and reaps it.
  void kill_now();
  /// Waits for it to end by itself; returns its exit code (128 + signal if killed).
  int wait();

 private:
  pid_t pid_ = -1;
};

}  // namespace crashsweep::process
