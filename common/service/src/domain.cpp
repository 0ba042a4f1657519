#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include <crashsweep/service/domain.hpp>

namespace crashsweep::service {

dds_domainid_t require_domain(long domain) {
  // Cyclone maps a domain to UDP ports 7400 + 250 d + ...: above 230 they overflow
  if (domain < 0 || domain > 230)
    throw std::invalid_argument(fmt::format("DDS domain {} is outside [0, 230]", domain));
  return static_cast<dds_domainid_t>(domain);
}

dds_domainid_t domain_from_environment() {
  const char* text = std::getenv("CRASHSWEEP_DOMAIN");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  errno = 0;
  const long domain = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0')
    throw std::invalid_argument(fmt::format("CRASHSWEEP_DOMAIN='{}' is not a domain id", text));
  return require_domain(domain);
}

dds_domainid_t domain_or_environment(const std::optional<long>& option) {
  return option ? require_domain(*option) : domain_from_environment();
}

}  // namespace crashsweep::service
