// crashsweep-coordinator: hands the cases of submitted jobs to the worker pool and keeps the
// summary store.
#include <atomic>
#include <csignal>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <crashsweep/service/dds_config.hpp>
#include <crashsweep/service/domain.hpp>

#include "coordinator.hpp"

namespace {

std::atomic<bool> stop_requested{false};

void request_stop(int /*signal*/) { stop_requested.store(true); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"crashsweep-coordinator: runs sweep jobs on a pool of crashsweep-worker processes"};
  crashsweep::coordinator::CoordinatorOptions options;
  std::optional<long> domain;
  app.add_option("--store", options.store, "SQLite summary store")->capture_default_str();
  app.add_option("--lease-s", options.lease_s,
                 "a case not reported within this many seconds is assigned again")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id (default $CRASHSWEEP_DOMAIN or 0)");
  CLI11_PARSE(app, argc, argv);

  spdlog::set_default_logger(spdlog::stderr_color_st("coordinator"));
  crashsweep::service::default_to_loopback();
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    options.domain = crashsweep::service::domain_or_environment(domain);
  } catch (const std::invalid_argument& error) {
    std::cerr << "crashsweep-coordinator: " << error.what() << '\n';
    return 2;
  }
  try {
    crashsweep::coordinator::Coordinator coordinator(options);
    coordinator.run(stop_requested);
  } catch (const std::exception& error) {
    std::cerr << "crashsweep-coordinator: " << error.what() << '\n';
    return 3;
  }
  return 0;
}
