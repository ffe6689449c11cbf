#include "source_files.hpp"

#include <functional>
#include <string_view>

#include <fstream>
#include <sstream>

namespace vermeer::lang {

int SourceFiles::add(std::string name, std::filesystem::path path, std::string text) {
  files_.push_back({std::move(name), std::move(path), std::move(text)});
  return static_cast<int>(files_.size()) - 1;
}

std::uint64_t SourceFiles::digest() const {
  // The standard library's string hash (fast on a 40 MB mesh include),
  // combined in order; stable for one build, which is all a render's
  // state file needs.
  std::uint64_t d = 0xcbf29ce484222325ull;
  auto mix = [&d](std::string_view bytes) {
    d ^= std::hash<std::string_view>{}(bytes) + 0x9e3779b97f4a7c15ull + (d << 6) + (d >> 2);
  };
  for (const SourceFile& f : files_) {
    mix(f.name);
    mix(f.text);
  }
  return d;
}

int SourceFiles::find(const std::string& name) const {
  for (std::size_t i = 0; i < files_.size(); ++i)
    if (files_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string SourceFiles::line_text(const std::string& name, int line) const {
  const int index = find(name);
  if (index < 0 || line < 1) return {};
  const std::string& text = files_[static_cast<std::size_t>(index)].text;
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  std::size_t end = text.find('\n', start);
  if (end == std::string::npos) end = text.size();
  if (end > start && text[end - 1] == '\r') --end;
  return text.substr(start, end - start);
}

std::optional<std::string> SourceFiles::read(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  // A regular file is read in one piece into a string of its size (a
  // mesh include is tens of megabytes: no stream buffer copies).
  const auto size = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
  if (!ec && size > 0) {
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (in.gcount() == static_cast<std::streamsize>(size)) {
      // Anything the file gained since its size was taken.
      std::ostringstream rest;
      rest << in.rdbuf();
      text += rest.str();
      return text;
    }
    in.clear();
    in.seekg(0);
  }
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::optional<std::filesystem::path> SourceFiles::find_include(
    const std::string& name, const std::filesystem::path& including_folder,
    const std::filesystem::path& scene_folder, const std::vector<std::filesystem::path>& library) {
  const std::filesystem::path wanted(name);
  std::error_code ec;
  if (wanted.is_absolute()) {
    if (std::filesystem::is_regular_file(wanted, ec)) return wanted;
    return std::nullopt;
  }
  std::vector<std::filesystem::path> folders{including_folder, scene_folder};
  folders.insert(folders.end(), library.begin(), library.end());
  for (const auto& folder : folders) {
    const auto candidate = folder.empty() ? wanted : folder / wanted;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

bool SourceFiles::inside_folder(const std::filesystem::path& file, const std::filesystem::path& folder) {
  if (folder.empty()) return false;
  std::error_code ec;
  const auto f = std::filesystem::weakly_canonical(file, ec);
  if (ec) return false;
  const auto d = std::filesystem::weakly_canonical(folder, ec);
  if (ec) return false;
  auto fi = f.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++fi) {
    if (di->empty()) continue;  // a trailing separator
    if (fi == f.end() || *fi != *di) return false;
  }
  return true;
}

}  // namespace vermeer::lang
