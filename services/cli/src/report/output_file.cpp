#include "output_file.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace crashsweep::cli {

void write_output_file(const std::filesystem::path& path, std::string_view content) {
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  if (error)
    throw std::runtime_error("cannot make " + path.parent_path().string() + ": " + error.message());
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(content.data(), static_cast<std::streamsize>(content.size()));
  file.close();
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace crashsweep::cli
