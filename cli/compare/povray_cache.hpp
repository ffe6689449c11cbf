#pragma once
// POV-Ray's renders, kept between runs of `vermeer compare`.
//
// A corpus of a few hundred scenes takes POV-Ray most of an hour; while
// vermeer changes, POV-Ray's image of an unchanged scene does not. A render
// is reused when everything that could change it is unchanged: the scene
// file, the other files of its folder (includes, images, fonts, data), the
// switches, the POV-Ray executable and its library of include files. The
// key is a hash of those contents (names, sizes and modification times for
// the executable and the library, which only a package upgrade changes).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vermeer::cli {

struct CachedPovrayRun {
  double wall_seconds = 0;
  long peak_memory_kib = 0;
};

class PovrayCache {
 public:
  /// An empty `folder` disables the cache.
  explicit PovrayCache(std::filesystem::path folder) : folder_(std::move(folder)) {}

  /// $XDG_CACHE_HOME/vermeer/povray, else ~/.cache/vermeer/povray; empty
  /// when neither variable is set.
  static std::filesystem::path default_folder();

  bool enabled() const { return !folder_.empty(); }

  /// The key of one render: a hex string.
  static std::string key(const std::filesystem::path& scene, const std::vector<std::string>& switches,
                         const std::filesystem::path& povray_executable, const std::filesystem::path& library);

  /// Copies the cached image to `image` and returns its run's figures.
  std::optional<CachedPovrayRun> fetch(const std::string& key, const std::filesystem::path& image) const;
  /// Keeps a successful render. Failures to write are ignored: a cache
  /// that cannot be written is a slower run, not a wrong one.
  void store(const std::string& key, const std::filesystem::path& image, const CachedPovrayRun& run) const;

 private:
  std::filesystem::path folder_;
};

}  // namespace vermeer::cli
