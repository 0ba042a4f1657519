#pragma once

namespace crashsweep::cli {

/// Exit codes of every crashsweep command (docs/architecture.md "Command line").
enum ExitCode : int {
  kExitOk = 0,                  ///< all good
  kExitCasesFailed = 1,         ///< finished, but some cases failed
  kExitInvalidInput = 2,        ///< usage or invalid input: nothing run, nothing written
  kExitServiceUnavailable = 3,  ///< a service could not be reached or started
  kExitServiceDied = 4,         ///< a service `run` started died under it
};

}  // namespace crashsweep::cli
