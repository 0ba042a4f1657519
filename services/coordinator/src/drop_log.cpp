#include "drop_log.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace crashsweep::coordinator {

std::optional<std::string> DropLog::dropped(const std::string& what, Clock::time_point now) {
  // a flood of ever new messages (forged worker ids) is counted under one kind
  const std::string key =
      kinds_.size() < kMaxKinds || kinds_.count(what) > 0 ? what : std::string("other samples");
  const auto [kind, first] = kinds_.try_emplace(key);
  std::optional<std::string> line;
  if (first) {
    line = fmt::format("dropped: {}", key);
  } else {
    ++kind->second.unsaid;
    if (now - kind->second.said < interval_) return std::nullopt;
    line = fmt::format("dropped {} more: {}", kind->second.unsaid, key);
  }
  kind->second.unsaid = 0;
  kind->second.said = now;
  spdlog::warn("{}", *line);
  return line;
}

}  // namespace crashsweep::coordinator
