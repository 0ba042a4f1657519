// crashsweep-worker: one worker of the pool; runs the cases the coordinator assigns to it.
#include <algorithm>
#include <thread>

#include <CLI/CLI.hpp>

#include <crashsweep/process/cpu_limit.hpp>
#include <crashsweep/service/service_main.hpp>

#include "worker.hpp"

int main(int argc, char** argv) {
  CLI::App app{"crashsweep-worker: runs the crash cases a crashsweep coordinator assigns to it"};
  crashsweep::worker::WorkerOptions options;
  // the CPUs this process may use: its affinity and its cgroup's quota
  options.slots = crashsweep::process::usable_cpus();
  app.add_option("--slots", options.slots,
                 "cases run at once (default: the CPUs it may use, its cgroup quota counted)")
      ->check(CLI::Range(1U, 256U));
  app.add_option("--id", options.id, "worker id (default HOST:PID)");
  return crashsweep::service::run_service(
      "worker", app, argc, argv,
      [&](const crashsweep::service::ServiceSetup& setup, crashsweep::service::StopRequest& stop) {
        options.domain = setup.domain;
        options.key = setup.key;
        crashsweep::worker::Worker worker(options);
        worker.run(stop);
      });
}
