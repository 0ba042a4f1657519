#include <array>
#include <fstream>
#include <iterator>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <stdexcept>
#include <sys/stat.h>

#include <fmt/format.h>

#include <crashsweep/service/pool_key.hpp>

namespace crashsweep::service {

PoolKey PoolKey::from_file(const std::filesystem::path& file) {
  // a secret others can read is no secret; its group may read it (a Kubernetes Secret mounted
  // 0440 for the pod's fsGroup, a systemd credential) but never change it
  struct stat status {};
  if (::stat(file.c_str(), &status) != 0)
    throw std::invalid_argument(fmt::format("--secret-file {}: cannot be read", file.string()));
  if ((status.st_mode & (S_IRWXO | S_IWGRP | S_IXGRP)) != 0)
    throw std::invalid_argument(fmt::format(
        "--secret-file {}: others may use it or its group change it (mode {:o}); chmod 600 it",
        file.string(), status.st_mode & 0777U));
  std::ifstream input(file, std::ios::binary);
  if (!input)
    throw std::invalid_argument(fmt::format("--secret-file {}: cannot be read", file.string()));
  std::string bytes{std::istreambuf_iterator<char>(input), std::istreambuf_iterator<char>()};
  // `openssl rand -hex 32 > F` and an editor both end the line
  if (!bytes.empty() && bytes.back() == '\n') bytes.pop_back();
  if (!bytes.empty() && bytes.back() == '\r') bytes.pop_back();
  if (bytes.size() < kMinimumBytes)
    throw std::invalid_argument(
        fmt::format("--secret-file {}: holds {} bytes, fewer than the {} a secret needs",
                    file.string(), bytes.size(), kMinimumBytes));
  return from_bytes(bytes);
}

PoolKey PoolKey::from_bytes(std::string_view bytes) {
  if (bytes.size() < kMinimumBytes)
    throw std::invalid_argument(
        fmt::format("a pool secret needs {} bytes or more, not {}", kMinimumBytes, bytes.size()));
  PoolKey key;
  key.secret_.assign(bytes.begin(), bytes.end());
  return key;
}

std::string PoolKey::tag(std::string_view content) const {
  if (!present()) return {};
  std::array<unsigned char, EVP_MAX_MD_SIZE> mac{};
  unsigned int length = 0;
  if (HMAC(EVP_sha256(), secret_.data(), static_cast<int>(secret_.size()),
           reinterpret_cast<const unsigned char*>(content.data()), content.size(), mac.data(),
           &length) == nullptr)
    throw std::runtime_error("HMAC-SHA256 failed (OpenSSL)");
  std::string hex;
  hex.reserve(std::size_t{2} * length);
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", mac[i]);
  return hex;
}

bool PoolKey::accepts(std::string_view content, std::string_view tag) const {
  if (!present()) return true;
  const std::string expected = this->tag(content);
  // a wrong length is no secret; equal lengths are compared without an early exit
  return tag.size() == expected.size() &&
         CRYPTO_memcmp(tag.data(), expected.data(), expected.size()) == 0;
}

}  // namespace crashsweep::service
