#include "local_pool.hpp"

#include <chrono>
#include <csignal>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/layout/install_layout.hpp>

namespace crashsweep::cli {
std::filesystem::path service_program(const std::string& name) {
  // the services are installed (and built) beside the crashsweep program, never looked up on PATH:
  // `run` starts the services of its own version
  std::filesystem::path program = layout::program_dir() / name;
  std::error_code error;
  if (!std::filesystem::is_regular_file(program, error))
    throw std::runtime_error(
        fmt::format("cannot find {}: it is not beside crashsweep ({})", name, program.string()));
  return program;
}

LocalPool::LocalPool(const std::filesystem::path& store, dds_domainid_t domain, unsigned workers,
                     const std::filesystem::path& log, const std::vector<std::string>& coordinator,
                     const std::vector<std::string>& shared)
    : log_(log) {
  const std::string domain_text = std::to_string(domain);
  try {
    std::vector<std::string> arguments{"--store", store.string(), "--domain", domain_text};
    arguments.insert(arguments.end(), coordinator.begin(), coordinator.end());
    arguments.insert(arguments.end(), shared.begin(), shared.end());
    start(service_program("crashsweep-coordinator"), arguments);
    const auto worker = service_program("crashsweep-worker");
    std::vector<std::string> worker_arguments{"--slots", "1", "--domain", domain_text};
    worker_arguments.insert(worker_arguments.end(), shared.begin(), shared.end());
    for (unsigned i = 0; i < workers; ++i) start(worker, worker_arguments);
  } catch (...) {
    stop();
    throw;
  }
}

LocalPool::~LocalPool() { stop(); }

void LocalPool::start(const std::filesystem::path& program,
                      const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{program.string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  // the children stop with this process if it dies first
  children_.emplace_back(argv, log_, SIGTERM);
}

bool LocalPool::coordinator_alive() const {
  return !children_.empty() && children_.front().alive();
}

std::optional<std::string> LocalPool::failure() const {
  if (children_.empty()) return std::nullopt;
  // how a child ended ("was killed by signal 9"), empty while it runs
  const auto ended = [](const process::ChildProcess& child) {
    const std::optional<int> code = child.exit_code();
    if (!code) return std::string();
    return *code > 128 ? fmt::format("was killed by signal {}", *code - 128)
                       : fmt::format("exited with code {}", *code);
  };
  std::string what;
  if (const std::string coordinator = ended(children_.front()); !coordinator.empty()) {
    what = fmt::format("the coordinator (pid {}) {}", children_.front().pid(), coordinator);
  } else {
    if (children_.size() < 2) return std::nullopt;
    std::string last;
    for (std::size_t i = 1; i < children_.size(); ++i) {
      const std::string worker = ended(children_[i]);
      if (worker.empty()) return std::nullopt;  // a worker still runs
      last = fmt::format("pid {} {}", children_[i].pid(), worker);
    }
    what = fmt::format("every worker (the last, {})", last);
  }
  // the services share one log: its last line is the last any of them said
  std::ifstream log(log_);
  std::string line;
  std::string last_line;
  while (std::getline(log, line)) {
    if (!line.empty()) last_line = line;
  }
  return last_line.empty() ? what : fmt::format("{}; the log's last line: {}", what, last_line);
}

void LocalPool::stop(std::chrono::milliseconds grace) {
  // workers first, so no result is written to a coordinator already gone; then each gets the
  // same grace to finish its current case
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) it->terminate();
  const auto deadline = std::chrono::steady_clock::now() + grace;
  for (auto& child : children_) child.finish_by(deadline);
  children_.clear();
}

}  // namespace crashsweep::cli
