// libFuzzer target: the model-data loaders (body, contact laws, vehicle, motorcycle, scene) on
// any bytes; the first byte picks the loader. A bad data file must come back as a
// DataFileError ("FILE:LINE: key: reason"); anything else escaping, a crash, a hang or a
// sanitizer report is a finding.
#include <cstddef>
#include <cstdint>

#include <crashsweep/datafile/toml_fields.hpp>
#include <crashsweep/sim/body_model.hpp>
#include <crashsweep/sim/contact_table.hpp>
#include <crashsweep/sim/ptw_model.hpp>
#include <crashsweep/sim/scene_constants.hpp>
#include <crashsweep/sim/vehicle_model.hpp>

#include "memory_file.hpp"

// the name libFuzzer calls
extern "C" int LLVMFuzzerTestOneInput(  // NOLINT(readability-identifier-naming)
    const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const crashsweep::fuzz::MemoryFile file(data + 1, size - 1, "model.toml");
  namespace sim = crashsweep::sim;
  try {
    switch (data[0] % 5) {
      case 0:
        (void)sim::BodyModel::load(file.path());
        break;
      case 1:
        (void)sim::ContactTable::load(file.path());
        break;
      case 2:
        (void)sim::VehicleModel::load(file.path());
        break;
      case 3:
        (void)sim::PtwModel::load(file.path());
        break;
      default:
        (void)sim::SceneConstants::load(file.path());
        break;
    }
  } catch (const crashsweep::datafile::DataFileError&) {
    // the one way a bad data file is refused
  }
  return 0;
}
