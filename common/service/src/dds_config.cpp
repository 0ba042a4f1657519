#include <cstdlib>

#include <crashsweep/service/dds_config.hpp>

#include "loopback_config.hpp"

namespace crashsweep::service {

const char* loopback_config() { return kLoopbackConfig; }

void default_to_loopback() {
  // Cyclone reads CYCLONEDDS_URI when the first entity is made; XML text is accepted as well as
  // a file:// address
  if (std::getenv("CYCLONEDDS_URI") == nullptr) setenv("CYCLONEDDS_URI", kLoopbackConfig, 1);
}

}  // namespace crashsweep::service
