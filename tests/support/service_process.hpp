#pragma once

// A service started in the background for a test: a coordinator, a worker, a cli waiting on a
// job. Its output goes to a log file; it is stopped (SIGTERM, then SIGKILL) when this goes, and
// killed if the test process dies first.
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace crashsweep::testing {

class ServiceProcess {
 public:
  ServiceProcess(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
    std::vector<std::string> copy = arguments;
    std::vector<char*> argv;
    argv.reserve(copy.size() + 1);
    for (auto& argument : copy) argv.push_back(argument.data());
    argv.push_back(nullptr);
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("cannot fork for " + arguments.front());
    if (pid_ == 0) {
      // a test that dies (a crash, a timeout) takes its services with it: a survivor on the
      // domain would answer the next run's requests
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(127);
      const int null_fd = open("/dev/null", O_RDONLY);
      const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      dup2(null_fd, 0);
      dup2(log_fd, 1);
      dup2(log_fd, 2);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~ServiceProcess() {
    if (pid_ <= 0) return;
    kill(pid_, SIGCONT);
    kill(pid_, SIGTERM);
    for (int i = 0; i < 200 && !exited(); ++i) usleep(50000);
    if (!exited()) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ServiceProcess(const ServiceProcess&) = delete;
  ServiceProcess& operator=(const ServiceProcess&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }
  void signal(int number) const { kill(pid_, number); }
  /// Kills it with SIGKILL and reaps it.
  void kill_now() {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  /// Waits for it to end by itself; returns its exit code (128 + signal if killed).
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  bool exited() {
    int status = 0;
    return waitpid(pid_, &status, WNOHANG) == pid_;
  }
  pid_t pid_ = -1;
};

}  // namespace crashsweep::testing
