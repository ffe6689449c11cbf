#pragma once
// POV-Ray colours carry five channels: red, green, blue, filter, transmit
// (POV-Ray 3.7 documentation, "Color Expressions").

namespace vermeer {

struct Color5 {
  double red = 0, green = 0, blue = 0, filter = 0, transmit = 0;

  friend bool operator==(const Color5&, const Color5&) = default;
};

}  // namespace vermeer
