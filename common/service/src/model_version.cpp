#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include <crashsweep/layout/install_layout.hpp>
#include <crashsweep/service/model_version.hpp>
#include <crashsweep/study/fnv1a.hpp>

#include "model_source_hash.hpp"

namespace crashsweep::service {
namespace {

// every regular file under `dir`, by path relative to it, in name order
void add_directory(study::Fnv1a& hash, const std::filesystem::path& dir, const std::string& label) {
  std::error_code error;
  std::vector<std::filesystem::path> files;
  for (std::filesystem::recursive_directory_iterator it(dir, error), end; !error && it != end;
       it.increment(error)) {
    if (!it->is_regular_file()) continue;
    files.push_back(std::filesystem::relative(it->path(), dir));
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

std::string model_version() { return model_version_with(kModelSourceHash); }

std::string model_version_with(const std::string& source_hash) {
  study::Fnv1a hash;
  // one folder holds the whole model, the ride model's as planar/ (common/layout)
  add_directory(hash, layout::model_data_dir(), "model");
  hash.add(fmt::format("sources\n{}\n", source_hash));
  return fmt::format("{:016x}", hash.value());
}

const char* model_source_hash() { return kModelSourceHash; }

}  // namespace crashsweep::service
