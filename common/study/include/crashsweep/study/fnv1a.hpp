#pragma once

#include <cstdint>
#include <string_view>

namespace crashsweep::study {

/// The 64-bit FNV-1a hash, fed piece by piece: what case keys and the model version are made of
/// (stable across builds and machines, unlike std::hash).
class Fnv1a {
 public:
  void add(std::string_view bytes) {
    for (const char c : bytes) {
      hash_ ^= static_cast<unsigned char>(c);
      hash_ *= 1099511628211ULL;
    }
  }
  [[nodiscard]] std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

}  // namespace crashsweep::study
