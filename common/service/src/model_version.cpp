#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include <crashsweep/planar/ride_model.hpp>
#include <crashsweep/service/model_version.hpp>
#include <crashsweep/sim/contact_table.hpp>

namespace crashsweep::service {
namespace {

class Fnv1a {
 public:
  void add(const std::string& bytes) {
    for (const char c : bytes) {
      hash_ ^= static_cast<unsigned char>(c);
      hash_ *= 1099511628211ULL;
    }
  }
  [[nodiscard]] std::string hex() const { return fmt::format("{:016x}", hash_); }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

// every regular file under `dir`, by path relative to it, in name order
void add_directory(Fnv1a& hash, const std::filesystem::path& dir, const std::string& label) {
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
  Fnv1a hash;
  add_directory(hash, sim::model_data_dir(), "sim");
  add_directory(hash, planar::ride_data_dir(), "planar");
  return hash.hex();
}

}  // namespace crashsweep::service
