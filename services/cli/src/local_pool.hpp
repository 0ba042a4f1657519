#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <dds/dds.h>

#include <crashsweep/process/child_process.hpp>

namespace crashsweep::cli {

/// A coordinator and workers as child processes of this one, on one DDS domain (what
/// `crashsweep run` starts). Their logs go to `log`. They are stopped (SIGTERM, then SIGKILL
/// after a grace period) when this goes, and get SIGTERM if this process dies first.
class LocalPool {
 public:
  /// Starts the coordinator on `store` (with the further options `coordinator`) and `workers`
  /// workers of one slot each, every one of them with the options `shared` too (the pool's
  /// secret). Throws std::runtime_error if a program cannot be found or started.
  LocalPool(const std::filesystem::path& store, dds_domainid_t domain, unsigned workers,
            const std::filesystem::path& log, const std::vector<std::string>& coordinator = {},
            const std::vector<std::string>& shared = {});
  ~LocalPool();
  LocalPool(const LocalPool&) = delete;
  LocalPool& operator=(const LocalPool&) = delete;

  /// Stops every child and waits for it, each at most `grace` before SIGKILL. Safe to call
  /// twice.
  void stop(std::chrono::milliseconds grace = std::chrono::seconds(10));

  /// True while the coordinator runs.
  [[nodiscard]] bool coordinator_alive() const;

  /// What has gone wrong with the pool, if anything has: the coordinator has exited, or every
  /// worker has ("the coordinator (pid 4242) was killed by signal 9; the log's last line: ...").
  [[nodiscard]] std::optional<std::string> failure() const;

 private:
  void start(const std::filesystem::path& program, const std::vector<std::string>& arguments);

  std::filesystem::path log_;
  std::vector<process::ChildProcess> children_;  // the coordinator first
};

/// A service program (`crashsweep-coordinator`, `crashsweep-worker`): the one beside the running
/// crashsweep program, in an install's bin/ as in the build tree's.
/// @throws std::runtime_error if it is not there.
std::filesystem::path service_program(const std::string& name);

}  // namespace crashsweep::cli
