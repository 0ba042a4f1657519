#pragma once

#include <string>

namespace crashsweep::service {

/// This machine's host name ("localhost" if it has none): how workers and submitters name
/// themselves (HOST:PID).
std::string host_name();

}  // namespace crashsweep::service
