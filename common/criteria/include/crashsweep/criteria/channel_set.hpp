#pragma once

#include <string>
#include <vector>

#include <crashsweep/criteria/channel.hpp>

namespace crashsweep::criteria {

/// Named channels, e.g. the columns of a channel file or a simulation's sensors.
struct ChannelSet {
  std::vector<std::string> names;
  std::vector<Channel> channels;

  /// The channel called `name`. Throws std::out_of_range if there is none.
  [[nodiscard]] const Channel& channel(const std::string& name) const;
  /// Adds an empty channel with this sampling; returns its index.
  std::size_t add(const std::string& name, double start_time_s, double sample_rate_hz);
  /// The channels of `selected`, in that order (std::out_of_range for an unknown name).
  [[nodiscard]] std::vector<Channel> select(const std::vector<std::string>& selected) const;
  /// Shortens every channel to `samples` values.
  void truncate(std::size_t samples);
};

}  // namespace crashsweep::criteria
