// crashsweep-worker: one worker of the pool; runs the cases the coordinator assigns to it.
#include <atomic>
#include <csignal>
#include <iostream>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <crashsweep/service/dds_config.hpp>
#include <crashsweep/service/domain.hpp>

#include "worker.hpp"

namespace {

std::atomic<bool> stop_requested{false};

void request_stop(int /*signal*/) { stop_requested.store(true); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"crashsweep-worker: runs the crash cases a crashsweep coordinator assigns to it"};
  crashsweep::worker::WorkerOptions options;
  options.slots = std::max(1U, std::thread::hardware_concurrency());
  std::optional<long> domain;
  app.add_option("--slots", options.slots, "cases run at once (default: the number of cores)")
      ->check(CLI::Range(1U, 256U));
  app.add_option("--id", options.id, "worker id (default HOST:PID)");
  app.add_option("--domain", domain, "DDS domain id (default $CRASHSWEEP_DOMAIN or 0)");
  CLI11_PARSE(app, argc, argv);

  spdlog::set_default_logger(spdlog::stderr_color_st("worker"));
  crashsweep::service::default_to_loopback();
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    options.domain = crashsweep::service::domain_or_environment(domain);
  } catch (const std::invalid_argument& error) {
    std::cerr << "crashsweep-worker: " << error.what() << '\n';
    return 2;
  }
  try {
    crashsweep::worker::Worker worker(options);
    worker.run(stop_requested);
  } catch (const std::exception& error) {
    std::cerr << "crashsweep-worker: " << error.what() << '\n';
    return 3;
  }
  return 0;
}
