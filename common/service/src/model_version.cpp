#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include <crashsweep/planar/ride_model.hpp>
#include <crashsweep/service/model_version.hpp>
#include <crashsweep/sim/contact_table.hpp>
#include <crashsweep/study/fnv1a.hpp>

namespace crashsweep::service {
namespace {

// every regular file under `dir`, by path relative to it, in name order
void add_directory(study::Fnv1a& hash, const std::filesystem::path& dir, const std::string& label) {
  std::error_code error;
  std::vector<std::filesystem::path> files;
  for (std::filesystem::recursive_directory_iterator it(dir, error), end; !error && it != end;
       it.increment(error)) {
    if (it->is_regular_file()) files.push_back(std::filesystem::relative(it->path(), dir));
  }
  if (error)
    throw std::runtime_error(
        fmt::format("model data {}: cannot be read: {}", dir.string(), error.message()));
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    std::ifstream input(dir / file, std::ios::binary);
    if (!input)
      throw std::runtime_error(fmt::format("model data {}: cannot be read", (dir / file).string()));
    // the name and the length delimit each file's bytes
    const std::string bytes{std::istreambuf_iterator<char>(input),
                            std::istreambuf_iterator<char>()};
    hash.add(fmt::format("{}/{}\n{}\n", label, file.generic_string(), bytes.size()));
    hash.add(bytes);
  }
}

}  // namespace

std::string model_version() {
  study::Fnv1a hash;
  add_directory(hash, sim::model_data_dir(), "sim");
  add_directory(hash, planar::ride_data_dir(), "planar");
  return fmt::format("{:016x}", hash.value());
}

}  // namespace crashsweep::service
