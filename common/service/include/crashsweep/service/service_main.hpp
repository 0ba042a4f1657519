#pragma once

#include <array>
#include <functional>

#include <CLI/CLI.hpp>
#include <dds/dds.h>

#include <crashsweep/service/stop_request.hpp>

namespace crashsweep::service {

/// The levels `--log-level` takes, quietest last; "info" by default.
inline constexpr std::array<const char*, 5> kLogLevels{"trace", "debug", "info", "warn", "error"};

/// What the coordinator's and the worker's main() share: adds the options every service takes to
/// `app` (`--domain`, default $CRASHSWEEP_DOMAIN or 0; `--log-level`, one of kLogLevels) and
/// parses `argv`; then logs to stderr under `program`'s name at that level, uses the built-in
/// loopback DDS configuration unless CYCLONEDDS_URI is set, takes SIGINT and SIGTERM on a thread
/// of their own (blocked everywhere else) and turns them into a StopRequest, and calls
/// `serve(domain, stop)` until it returns. Returns the exit code: 0 (also for --help), 2 for a
/// bad option or domain (named on stderr, nothing set up) or `serve` throwing
/// std::invalid_argument (bad input: an unusable store file), 3 if `serve` throws anything else
/// (DDS or the store could not be set up), the reason on stderr.
int run_service(const char* program, CLI::App& app, int argc, char** argv,
                const std::function<void(dds_domainid_t, StopRequest&)>& serve);

}  // namespace crashsweep::service
