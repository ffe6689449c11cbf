#pragma once
// The frames of an animation and the part of the image to render, as
// POV-Ray 3.7 reads them from its options ("Animation Options",
// "Subsets of Animation Frames", "Partial Output Options").

#include "render_request.hpp"

#include <vermeer/kernel/render_checkpoint.hpp>

#include <filesystem>
#include <optional>
#include <vector>

namespace vermeer::cli {

struct AnimationFrame {
  int number = 0;
  double clock = 0.0;
};

struct Animation {
  bool on = false;               ///< false: one still image, not numbered
  std::vector<AnimationFrame> frames;
  /// What the scene sees (initial_frame, final_frame, ...). With
  /// Cyclic_Animation POV-Ray counts one frame more at the end.
  int initial_frame = 0, final_frame = 0;
  double initial_clock = 0.0, final_clock = 0.0;
  int digits = 0;                ///< of the frame number in file names
};

/// The frames the request asks for (POV-Ray's AnimationProcessing):
/// clock = initial_clock + (frame - initial_frame) * delta, delta =
/// (final_clock - initial_clock) / (final_frame - initial_frame).
Animation animation_of(const RenderRequest& request);

/// `scene.png` for frame 7 of 120 is `scene007.png`: the number, padded
/// with zeros to the final frame's digits, before the extension.
std::filesystem::path frame_path(const std::filesystem::path& path, int frame, int digits);

/// The pixels +SR/+ER/+SC/+EC select: a value in [0, 1) (an end value in
/// [0, 1]) is a fraction of the image, anything else a 1-based row or
/// column number, the end included. Unset when the whole image is asked
/// for. Throws OptionError when no pixel is left.
std::optional<PixelRect> render_region(const RenderRequest& request);

}  // namespace vermeer::cli
