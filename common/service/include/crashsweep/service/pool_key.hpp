#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace crashsweep::service {

/// The secret a pool shares (`--secret-file`), or none: an open pool, where the DDS domain is a
/// trusted network. With a secret, every sample a process writes carries an HMAC-SHA256 of its
/// content under it, and every sample read without a valid one is refused (messages.hpp).
class PoolKey {
 public:
  /// No secret: nothing is tagged and nothing is refused.
  PoolKey() = default;

  /// The secret in `file`: its bytes, less a trailing newline.
  /// @throws std::invalid_argument naming the file if it cannot be read, others may read or
  ///   write it or its group write it (chmod 600 it; 640 lets a service's group read it), or it
  ///   holds fewer than kMinimumBytes bytes.
  static PoolKey from_file(const std::filesystem::path& file);

  /// The secret `bytes` themselves (tests, the fuzz targets).
  /// @throws std::invalid_argument if there are fewer than kMinimumBytes.
  static PoolKey from_bytes(std::string_view bytes);

  /// True if a secret is set.
  [[nodiscard]] bool present() const { return !secret_.empty(); }

  /// The HMAC-SHA256 of `content` under the secret in lower-case hex (64 characters); empty
  /// without a secret.
  [[nodiscard]] std::string tag(std::string_view content) const;

  /// True if `tag` is the tag of `content` (compared in constant time); true for anything
  /// without a secret.
  [[nodiscard]] bool accepts(std::string_view content, std::string_view tag) const;

  /// The shortest secret taken, in bytes (128 bits).
  static constexpr std::size_t kMinimumBytes = 16;

 private:
  std::vector<unsigned char> secret_;
};

}  // namespace crashsweep::service
