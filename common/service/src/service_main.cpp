#include <csignal>
#include <exception>
#include <iostream>
#include <stdexcept>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <crashsweep/service/dds_config.hpp>
#include <crashsweep/service/domain.hpp>
#include <crashsweep/service/service_main.hpp>

namespace crashsweep::service {
namespace {

std::atomic<bool> stop_requested{false};

void request_stop(int /*signal*/) { stop_requested.store(true); }

}  // namespace

int run_service(const char* program, const std::optional<long>& domain,
                const std::function<void(dds_domainid_t, const std::atomic<bool>&)>& serve) {
  spdlog::set_default_logger(spdlog::stderr_color_st(program));
  default_to_loopback();
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  dds_domainid_t id = 0;
  try {
    id = domain_or_environment(domain);
  } catch (const std::invalid_argument& error) {
    std::cerr << "crashsweep-" << program << ": " << error.what() << '\n';
    return 2;
  }
  try {
    serve(id, stop_requested);
  } catch (const std::exception& error) {
    std::cerr << "crashsweep-" << program << ": " << error.what() << '\n';
    return 3;
  }
  return 0;
}

}  // namespace crashsweep::service
