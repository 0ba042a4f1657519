#pragma once
// A fuzz input as a file the readers under test open by path: an anonymous memory file
// (memfd), reached through /proc/self/fd, gone when closed. Nothing touches the disk.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <sys/mman.h>
#include <unistd.h>

namespace crashsweep::fuzz {

class MemoryFile {
 public:
  MemoryFile(const std::uint8_t* data, std::size_t size, const char* name)
      : fd_(memfd_create(name, 0)) {
    if (fd_ < 0) throw std::runtime_error("memfd_create failed");
    for (std::size_t written = 0; written < size;) {
      const ssize_t n = write(fd_, data + written, size - written);
      if (n <= 0) throw std::runtime_error("cannot write the memory file");
      written += static_cast<std::size_t>(n);
    }
  }
  ~MemoryFile() { close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  [[nodiscard]] std::filesystem::path path() const {
    return "/proc/self/fd/" + std::to_string(fd_);
  }

 private:
  int fd_;
};

}  // namespace crashsweep::fuzz
