#pragma once

#include <array>
#include <functional>

#include <CLI/CLI.hpp>
#include <dds/dds.h>

#include <crashsweep/service/pool_key.hpp>
#include <crashsweep/service/stop_request.hpp>

namespace crashsweep::service {

/// The levels `--log-level` takes, quietest last; "info" by default.
inline constexpr std::array<const char*, 5> kLogLevels{"trace", "debug", "info", "warn", "error"};

/// What run_service found on the command line for the service to use.
struct ServiceSetup {
  dds_domainid_t domain = 0;
  PoolKey key;  ///< the pool's secret (`--secret-file`), or none
};

/// The pool secret of `--secret-file`, else of the file $CRASHSWEEP_SECRET_FILE names, else none.
/// @throws std::invalid_argument naming the file if it is unusable (PoolKey::from_file).
PoolKey pool_key_or_environment(const std::string& secret_file);

/// What the coordinator's and the worker's main() share: adds the options every service takes to
/// `app` (`--domain`, default $CRASHSWEEP_DOMAIN or 0; `--log-level`, one of kLogLevels;
/// `--secret-file`, default $CRASHSWEEP_SECRET_FILE, see pool_key_or_environment) and
/// parses `argv`; then logs to stderr under `program`'s name at that level, uses the built-in
/// loopback DDS configuration unless CYCLONEDDS_URI is set, takes SIGINT and SIGTERM on a thread
/// of their own (blocked everywhere else) and turns them into a StopRequest, and calls
/// `serve(setup, stop)` until it returns. Returns the exit code: 0 (also for --help), 2 for a
/// bad option, domain or secret file (named on stderr, nothing set up) or `serve` throwing
/// std::invalid_argument (bad input: an unusable store file), 3 if `serve` throws anything else
/// (DDS or the store could not be set up), the reason on stderr.
int run_service(const char* program, CLI::App& app, int argc, char** argv,
                const std::function<void(const ServiceSetup&, StopRequest&)>& serve);

}  // namespace crashsweep::service
