#include <algorithm>
#include <stdexcept>

#include <crashsweep/criteria/channel_set.hpp>

namespace crashsweep::criteria {

const Channel& ChannelSet::channel(const std::string& name) const {
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) throw std::out_of_range("no channel '" + name + "'");
  return channels[static_cast<std::size_t>(found - names.begin())];
}

std::size_t ChannelSet::add(const std::string& name, double start_time_s, double sample_rate_hz) {
  names.push_back(name);
  channels.push_back(Channel{start_time_s, sample_rate_hz, {}});
  return channels.size() - 1;
}

std::vector<Channel> ChannelSet::select(const std::vector<std::string>& selected) const {
  std::vector<Channel> result;
  result.reserve(selected.size());
  for (const auto& name : selected) result.push_back(channel(name));
  return result;
}

void ChannelSet::truncate(std::size_t samples) {
  for (auto& one : channels) one.values.resize(std::min(samples, one.values.size()));
}

}  // namespace crashsweep::criteria
