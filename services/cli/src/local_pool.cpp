#include "local_pool.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

namespace crashsweep::cli {
namespace {

// how long a child may take to finish its current case and leave
constexpr auto kGrace = std::chrono::seconds(10);

}  // namespace

std::filesystem::path service_program(const std::string& name) {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error && std::filesystem::exists(self.parent_path() / name))
    return self.parent_path() / name;
  std::filesystem::path built =
      name == "crashsweep-coordinator" ? CRASHSWEEP_COORDINATOR_BINARY : CRASHSWEEP_WORKER_BINARY;
  if (std::filesystem::exists(built)) return built;
  throw std::runtime_error(
      fmt::format("cannot find {} beside {} or at {}", name, self.string(), built.string()));
}

LocalPool::LocalPool(const std::filesystem::path& store, dds_domainid_t domain, unsigned workers,
                     const std::filesystem::path& log)
    : log_(log) {
  const std::string domain_text = std::to_string(domain);
  try {
    coordinator_ = start(service_program("crashsweep-coordinator"),
                         {"--store", store.string(), "--domain", domain_text});
    const auto worker = service_program("crashsweep-worker");
    for (unsigned i = 0; i < workers; ++i) start(worker, {"--slots", "1", "--domain", domain_text});
  } catch (...) {
    stop();
    throw;
  }
}

LocalPool::~LocalPool() { stop(); }

pid_t LocalPool::start(const std::filesystem::path& program,
                       const std::vector<std::string>& arguments) {
  std::vector<std::string> argv_text{program.string()};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  argv.reserve(argv_text.size() + 1);
  for (auto& argument : argv_text) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0)
    throw std::runtime_error(
        fmt::format("cannot start {}: {}", program.string(), std::strerror(errno)));
  if (pid == 0) {
    // the child: stop with its parent, logs to the pool's log, no terminal input
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    const int null_fd = open("/dev/null", O_RDONLY);
    const int log_fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (null_fd >= 0) dup2(null_fd, 0);
    if (log_fd >= 0) {
      dup2(log_fd, 1);
      dup2(log_fd, 2);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  children_.push_back(pid);
  return pid;
}

bool LocalPool::coordinator_alive() const {
  return coordinator_ > 0 && waitpid(coordinator_, nullptr, WNOHANG) == 0;
}

void LocalPool::stop() {
  // workers first, so no result is written to a coordinator already gone
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) kill(*it, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + kGrace;
  for (const pid_t child : children_) {
    // a pidfd turns readable when the child exits: wait on it up to the deadline
    const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, child, 0));
    if (pidfd >= 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      pollfd exited{pidfd, POLLIN, 0};
      if (poll(&exited, 1, static_cast<int>(std::max<std::int64_t>(0, left.count()))) == 0)
        kill(child, SIGKILL);
      close(pidfd);
    } else {
      kill(child, SIGKILL);
    }
    int status = 0;
    waitpid(child, &status, 0);
  }
  children_.clear();
  coordinator_ = -1;
}

}  // namespace crashsweep::cli
