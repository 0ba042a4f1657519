#include <unistd.h>

#include <crashsweep/service/host.hpp>

namespace crashsweep::service {

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return "localhost";
  return name;
}

}  // namespace crashsweep::service
