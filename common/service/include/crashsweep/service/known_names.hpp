#pragma once

#include <crashsweep/study/job_file.hpp>

namespace crashsweep::service {

/// The names a job's parameters may take from the model data of this machine: `vehicle` is one
/// of the vehicle files (common/sim/data/vehicles) or "none". What the cli and the coordinator
/// check a job file against, so that a misspelt vehicle is refused with its file and line
/// instead of failing every case.
study::KnownNames known_names();

}  // namespace crashsweep::service
