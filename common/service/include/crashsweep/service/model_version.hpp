#pragma once

#include <string>

namespace crashsweep::service {

/// The version of the model a case runs on: 16 hex digits of a 64-bit FNV-1a hash over
///  - the names and bytes of every model data file under layout::model_data_dir() (the crash
///    model's, the ride model's in planar/ inside it), in name order: the anthropometry, contact
///    laws, vehicles, motorcycle, helmet and scene constants, the ride model;
///  - model_source_hash(): the build's hash of the sources of the libraries that compute a case
///    (runner, sim, planar, criteria, datafile).
/// A changed contact law, constant or line of physics code changes it, and with it every case
/// key, so stored results of another model are never reused. Workers announce theirs; the
/// coordinator assigns cases only to workers of its own version. Throws std::runtime_error if a
/// directory cannot be read.
std::string model_version();

/// The hash of the model's sources this program was built from (cmake/HashSources.cmake).
const char* model_source_hash();

/// model_version() as it would be for sources of hash `source_hash` (model_version() is
/// model_version_with(model_source_hash())).
std::string model_version_with(const std::string& source_hash);

}  // namespace crashsweep::service
