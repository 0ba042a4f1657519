#include <csignal>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>
#include <pthread.h>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <crashsweep/service/dds_config.hpp>
#include <crashsweep/service/domain.hpp>
#include <crashsweep/service/service_main.hpp>

namespace crashsweep::service {
namespace {

// SIGINT and SIGTERM ask to stop; SIGUSR2 only ends the signal thread when the service is done
sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR2);
  return set;
}

}  // namespace

PoolKey pool_key_or_environment(const std::string& secret_file) {
  if (!secret_file.empty()) return PoolKey::from_file(secret_file);
  if (const char* file = std::getenv("CRASHSWEEP_SECRET_FILE"); file != nullptr && *file != '\0')
    return PoolKey::from_file(file);
  return {};
}

int run_service(const char* program, CLI::App& app, int argc, char** argv,
                const std::function<void(const ServiceSetup&, StopRequest&)>& serve) {
  std::optional<long> domain;
  std::string log_level = "info";
  std::string secret_file;
  app.add_option("--domain", domain, "DDS domain id (default $CRASHSWEEP_DOMAIN or 0)");
  app.add_option("--secret-file", secret_file,
                 "the pool's shared secret: samples are tagged with HMAC-SHA256 under it and "
                 "untagged ones dropped (default $CRASHSWEEP_SECRET_FILE; none: an open pool)");
  app.add_option("--log-level", log_level, "least severe message logged (debug: every case)")
      ->check(CLI::IsMember(std::vector<std::string>(kLogLevels.begin(), kLogLevels.end())))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help is exit 0; a bad option is bad input, exit 2 like the crashsweep command's
    return app.exit(error) == 0 ? 0 : 2;
  }
  spdlog::set_default_logger(spdlog::stderr_color_mt(program));
  spdlog::set_level(spdlog::level::from_str(log_level));
  default_to_loopback();
  ServiceSetup setup;
  try {
    setup.domain = domain_or_environment(domain);
    setup.key = pool_key_or_environment(secret_file);
  } catch (const std::invalid_argument& error) {
    std::cerr << "crashsweep-" << program << ": " << error.what() << '\n';
    return 2;
  }
  // blocked before any thread starts (DDS's included), so only the signal thread takes them
  const sigset_t signals = stop_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  StopRequest stop;
  std::thread signal_thread([&stop, signals] {
    for (;;) {
      int taken = 0;
      if (sigwait(&signals, &taken) != 0) continue;
      if (taken == SIGUSR2) return;
      try {
        stop.request();
      } catch (const std::exception& error) {
        spdlog::error("stop request: {}", error.what());
      }
    }
  });
  int code = 0;
  try {
    if (setup.key.present())
      spdlog::info("pool secret set: samples without its HMAC-SHA256 are dropped");
    serve(setup, stop);
  } catch (const std::invalid_argument& error) {
    // bad input found while setting up (an unusable store file): nothing was written
    std::cerr << "crashsweep-" << program << ": " << error.what() << '\n';
    code = 2;
  } catch (const std::exception& error) {
    std::cerr << "crashsweep-" << program << ": " << error.what() << '\n';
    code = 3;
  }
  pthread_kill(signal_thread.native_handle(), SIGUSR2);
  signal_thread.join();
  return code;
}

}  // namespace crashsweep::service
