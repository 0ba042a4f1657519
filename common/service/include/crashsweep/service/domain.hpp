#pragma once

#include <optional>

#include <dds/dds.h>

namespace crashsweep::service {

/// The DDS domain the services meet on: $CRASHSWEEP_DOMAIN if set, else 0. Throws
/// std::invalid_argument if it is not an integer in [0, 230] (Cyclone's port mapping).
dds_domainid_t domain_from_environment();

/// Throws std::invalid_argument if `domain` is outside [0, 230].
dds_domainid_t require_domain(long domain);

/// A program's domain: its --domain option if given (checked as require_domain), else
/// domain_from_environment(). Throws std::invalid_argument.
dds_domainid_t domain_or_environment(const std::optional<long>& option);

}  // namespace crashsweep::service
