#pragma once
// An output file's kind is chosen by its extension, in any case (POV-Ray
// accepts image.PNG as it accepts image.png).

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace vermeer {

/// `path`'s extension with its dot, lower-cased (".png" for "a/Image.PNG").
inline std::string lowercase_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace vermeer
