#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include <crashsweep/layout/install_layout.hpp>

namespace crashsweep::layout {

std::filesystem::path program_dir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error)
    throw std::runtime_error(
        fmt::format("cannot find the running program (/proc/self/exe): {}", error.message()));
  return self.parent_path();
}

std::filesystem::path share_dir() {
  return (program_dir() / CRASHSWEEP_SHARE_FROM_BIN).lexically_normal();
}

std::filesystem::path model_data_dir() {
  // an explicit choice wins: it is how a calibration points at a modified copy of the model
  if (const char* dir = std::getenv("CRASHSWEEP_DATA_DIR"); dir != nullptr && *dir != '\0') {
    std::error_code error;
    if (!std::filesystem::is_directory(dir, error))
      throw std::runtime_error(
          fmt::format("the model data folder $CRASHSWEEP_DATA_DIR={} does not exist", dir));
    return dir;
  }
  std::filesystem::path installed = share_dir() / "model";
  std::error_code error;
  if (!std::filesystem::is_directory(installed, error))
    throw std::runtime_error(
        fmt::format("cannot find the model data: {} (beside the program) does not exist and "
                    "$CRASHSWEEP_DATA_DIR is not set",
                    installed.string()));
  return installed;
}

}  // namespace crashsweep::layout
