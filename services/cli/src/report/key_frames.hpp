#pragma once

#include <string>
#include <vector>

#include <crashsweep/sim/pose_recording.hpp>

namespace crashsweep::cli {

/// A moment a key frame shows: its label ("first contact + 50 ms") and time, s.
struct KeyMoment {
  std::string label;
  double time_s = 0.0;
};

/// Which way a key frame looks: from the side (the rider's left, x to the right, z up) or from
/// above (x to the right, y up).
enum class KeyView { kSide, kTop };

/// One SVG of the recording's shapes at each moment (the frame at or before it), side by side in
/// one row, the thesis's Figure 7-11 style: every shape's outline projected on the view's plane,
/// coloured by group, the road as a line in the side view, a 1 m scale bar. Throws
/// std::invalid_argument for an empty recording or no moments.
std::string key_frames_svg(const sim::PoseRecording& recording,
                           const std::vector<KeyMoment>& moments, KeyView view);

}  // namespace crashsweep::cli
