#pragma once

#include <filesystem>

/// Where crashsweep's programs find their files. An install and a build tree have the same
/// layout: the programs in `bin/`, the data in `share/crashsweep/` beside it (`model/` with the
/// ride model in `model/planar/`, `jobs/`, `cyclonedds/`). Nothing is looked up in the source
/// tree.
namespace crashsweep::layout {

/// The folder of the running program (the target of /proc/self/exe).
/// @throws std::runtime_error if /proc/self/exe cannot be read.
std::filesystem::path program_dir();

/// `share/crashsweep` of the tree the running program sits in
/// (`<program_dir>/../share/crashsweep`). It may not exist: a program copied out of its tree has
/// none.
/// @throws std::runtime_error if /proc/self/exe cannot be read.
std::filesystem::path share_dir();

/// The folder of the model data files: `$CRASHSWEEP_DATA_DIR` when it is set and not empty (a
/// model under study: calibration, a modified copy), else `share_dir() / "model"`.
/// @throws std::runtime_error naming both places if the folder chosen does not exist.
std::filesystem::path model_data_dir();

}  // namespace crashsweep::layout
