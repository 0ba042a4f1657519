#pragma once

#include <string>

namespace crashsweep::service {

/// The version of the model a case runs on: 16 hex digits of a 64-bit FNV-1a hash over the
/// names and bytes of every model data file (the crash model's directory, sim::model_data_dir(),
/// and the ride model's, planar::ride_data_dir()), in name order. A changed contact law changes
/// it, and with it every case key, so stored results of the old model are not reused. Workers
/// announce theirs; the coordinator assigns cases only to workers of its own version. Throws
/// std::runtime_error if a directory cannot be read.
std::string model_version();

}  // namespace crashsweep::service
