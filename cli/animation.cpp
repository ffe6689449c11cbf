#include "animation.hpp"

#include "povray_options.hpp"

#include <algorithm>
#include <string>

namespace vermeer::cli {

Animation animation_of(const RenderRequest& request) {
  Animation a;
  if (!request.final_frame || *request.final_frame <= 0) {
    a.frames.push_back({0, request.clock});
    return a;
  }
  a.on = true;
  a.initial_frame = std::max(request.initial_frame, 0);
  a.final_frame = std::max(*request.final_frame, a.initial_frame);
  a.initial_clock = request.initial_clock;
  a.final_clock = request.final_clock;
  const int step = std::max(request.frame_step, 1);
  if (request.cyclic_animation) ++a.final_frame;
  const int frames_in_all = a.final_frame - a.initial_frame + 1;
  // A subset bound of 0 or at least 1 is a frame number; between them a
  // fraction of the frames.
  auto subset_frame = [&](double value) {
    value = std::max(value, 0.0);
    return value == 0.0 || value >= 1.0 ? static_cast<int>(value) : static_cast<int>(frames_in_all * value);
  };
  int first = a.initial_frame;
  if (request.subset_start_frame) first = std::max(subset_frame(*request.subset_start_frame), a.initial_frame);
  int last = request.cyclic_animation ? a.final_frame - 1 : a.final_frame;
  if (request.subset_end_frame) last = std::max(subset_frame(*request.subset_end_frame), first);
  const double delta = a.final_frame > a.initial_frame
                           ? (a.final_clock - a.initial_clock) / (a.final_frame - a.initial_frame)
                           : 0.0;
  for (int frame = first; frame <= last; frame += step)
    a.frames.push_back({frame, a.initial_clock + delta * (frame - a.initial_frame)});
  a.digits = 1;
  for (int i = a.final_frame; i >= 10; i /= 10) ++a.digits;
  return a;
}

std::filesystem::path frame_path(const std::filesystem::path& path, int frame, int digits) {
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < digits) number.insert(0, static_cast<size_t>(digits) - number.size(), '0');
  std::filesystem::path out = path;
  out.replace_filename(path.stem().string() + number + path.extension().string());
  return out;
}

std::optional<PixelRect> render_region(const RenderRequest& request) {
  if (!request.start_row && !request.end_row && !request.start_column && !request.end_column) return std::nullopt;
  const int width = request.width, height = request.height;
  auto start = [](std::optional<double> v, int size) {
    if (!v) return 0;
    return *v >= 0.0 && *v < 1.0 ? static_cast<int>(size * *v) : static_cast<int>(*v) - 1;
  };
  auto end = [](std::optional<double> v, int size) {  // exclusive
    if (!v) return size;
    return *v >= 0.0 && *v <= 1.0 ? static_cast<int>(size * *v) : static_cast<int>(*v);
  };
  PixelRect r{start(request.start_column, width), start(request.start_row, height), end(request.end_column, width),
              end(request.end_row, height)};
  r = r.intersect(PixelRect{0, 0, width, height});
  if (r.empty())
    throw OptionError("the rows and columns given (+SR/+ER/+SC/+EC) select no pixel of the " + std::to_string(width) +
                      " x " + std::to_string(height) + " image");
  return r;
}

}  // namespace vermeer::cli
