#pragma once

#include <crashsweep/criteria/channel.hpp>

namespace crashsweep::criteria {

/// The level exceeded for a cumulative `duration_s` (the "3 ms criterion" for 3 ms), in the unit
/// of the channel. The signal is taken as piecewise linear between samples, and the level found by
/// bisection on the time above it, so the answer does not snap to sample values: for a half-sine
/// A sin(π t / T) it is A cos(π duration / (2 T)), i.e. A cos(3π / (2T)) for 3 ms with T in ms.
/// Throws std::invalid_argument if duration_s is not positive or longer than the record.
double clip_cumulative(const Channel& channel, double duration_s);

/// The level exceeded continuously for `duration_s`: the largest minimum over any window of that
/// length (windows on sample boundaries, duration rounded up to whole intervals).
/// Throws std::invalid_argument like clip_cumulative.
double clip_continuous(const Channel& channel, double duration_s);

/// The 3 ms clip of thesis 4.1.8.1, cumulative.
inline double clip_3ms(const Channel& channel) { return clip_cumulative(channel, 0.003); }

}  // namespace crashsweep::criteria
