#include <cmath>
#include <stdexcept>

#include <crashsweep/criteria/resultant.hpp>

namespace crashsweep::criteria {

Channel resultant(const Channel& x, const Channel& y, const Channel& z) {
  require_same_sampling(x, y, "resultant (x, y)");
  require_same_sampling(x, z, "resultant (x, z)");
  std::vector<double> values(x.values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = std::sqrt(x.values[i] * x.values[i] + y.values[i] * y.values[i] +
                          z.values[i] * z.values[i]);
  }
  return with_values(x, std::move(values));
}

Peak peak(const Channel& channel) {
  if (channel.values.empty()) throw std::invalid_argument("peak of an empty channel");
  std::size_t best = 0;
  for (std::size_t i = 1; i < channel.values.size(); ++i) {
    if (channel.values[i] > channel.values[best]) best = i;
  }
  return Peak{channel.values[best], channel.time_at(best)};
}

Peak peak_magnitude(const Channel& channel) {
  if (channel.values.empty()) throw std::invalid_argument("peak of an empty channel");
  std::size_t best = 0;
  for (std::size_t i = 1; i < channel.values.size(); ++i) {
    if (std::abs(channel.values[i]) > std::abs(channel.values[best])) best = i;
  }
  return Peak{channel.values[best], channel.time_at(best)};
}

}  // namespace crashsweep::criteria
