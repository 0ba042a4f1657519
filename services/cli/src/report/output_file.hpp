#pragma once

#include <filesystem>
#include <string_view>

namespace crashsweep::cli {

/// Writes `content` to `path` whole, making its folder if needed. Throws std::runtime_error
/// naming the path if it cannot.
void write_output_file(const std::filesystem::path& path, std::string_view content);

}  // namespace crashsweep::cli
