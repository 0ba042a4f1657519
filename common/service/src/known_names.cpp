#include <crashsweep/service/known_names.hpp>
#include <crashsweep/sim/vehicle_model.hpp>

namespace crashsweep::service {

study::KnownNames known_names() {
  std::vector<std::string> vehicles = sim::available_vehicles();
  vehicles.emplace_back("none");
  return {{"vehicle", vehicles}};
}

}  // namespace crashsweep::service
