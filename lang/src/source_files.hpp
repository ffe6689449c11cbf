#pragma once
// The text of every file read during a load, kept alive for macro bodies
// and error lines; and the include search order (POV-Ray 3.7 documentation,
// "The #include Directive" and "Library_Path"): the including file's
// folder, the scene's folder, then the library paths.

#include <cstdint>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vermeer::lang {

struct SourceFile {
  std::string name;   ///< as shown in positions
  std::filesystem::path path;  ///< empty for text in memory
  std::string text;
};

class SourceFiles {
 public:
  /// Adds text and returns its index.
  int add(std::string name, std::filesystem::path path, std::string text);
  const SourceFile& at(int index) const { return files_.at(static_cast<std::size_t>(index)); }
  /// The index of the file shown as `name`, or -1.
  int find(const std::string& name) const;
  /// The text of a 1-based line of a file (without its end of line).
  std::string line_text(const std::string& name, int line) const;

  /// A digest of every file added so far (names and texts, in order).
  std::uint64_t digest() const;

  /// Reads a file; nullopt when it cannot be opened.
  static std::optional<std::string> read(const std::filesystem::path& path);
  /// Finds an include file in the search order; nullopt when nowhere.
  static std::optional<std::filesystem::path> find_include(
      const std::string& name, const std::filesystem::path& including_folder,
      const std::filesystem::path& scene_folder, const std::vector<std::filesystem::path>& library);
  /// Whether `file` (resolved, with symbolic links followed) lies in `folder`
  /// or below it. False for an empty folder.
  static bool inside_folder(const std::filesystem::path& file, const std::filesystem::path& folder);

 private:
  std::deque<SourceFile> files_;
};

}  // namespace vermeer::lang
