#include "compare/povray_cache.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace vermeer::cli {
namespace {

/// FNV-1a, 64 bits: stable across runs and builds, which std::hash is not
/// promised to be. A cache key needs no cryptographic strength.
class Fnv1a {
 public:
  void add(const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      state_ ^= bytes[i];
      state_ *= 0x100000001b3ull;
    }
  }
  void add(const std::string& text) {
    add(text.data(), text.size());
    add("\0", 1);  // so that "ab"+"c" and "a"+"bc" differ
  }
  void add_number(long long v) { add(std::to_string(v)); }
  std::string hex() const {
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(state_));
    return b;
  }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};

void add_contents(Fnv1a& hash, const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) hash.add(buffer, static_cast<size_t>(in.gcount()));
}

void add_stamp(Fnv1a& hash, const fs::path& file) {
  std::error_code e;
  hash.add(file.filename().string());
  hash.add_number(static_cast<long long>(fs::file_size(file, e)));
  hash.add_number(static_cast<long long>(fs::last_write_time(file, e).time_since_epoch().count()));
}

/// The files of a folder in name order, so the key does not depend on the
/// order the file system lists them in.
std::vector<fs::path> files_of(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code e;
  for (fs::directory_iterator it(folder, e), end; !e && it != end; it.increment(e))
    if (it->is_regular_file(e)) files.push_back(it->path());
  std::sort(files.begin(), files.end());
  return files;
}

/// PATH search, as execvp does, so the key sees the executable that runs.
fs::path resolve(const fs::path& executable) {
  if (executable.has_parent_path()) return executable;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && access((fs::path(dir) / executable).c_str(), X_OK) == 0) return fs::path(dir) / executable;
  return executable;
}

}  // namespace

fs::path PovrayCache::default_folder() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "vermeer" / "povray";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "vermeer" / "povray";
  return {};
}

std::string PovrayCache::key(const fs::path& scene, const std::vector<std::string>& switches,
                             const fs::path& povray_executable, const fs::path& library) {
  Fnv1a hash;
  hash.add("vermeer povray cache 1");
  for (const std::string& s : switches) hash.add(s);
  hash.add("--scene");
  hash.add(scene.filename().string());
  constexpr std::uintmax_t kLargeFile = 64u << 20;  // bigger files count by stamp
  for (const fs::path& file : files_of(scene.parent_path())) {
    std::error_code e;
    if (fs::file_size(file, e) > kLargeFile) {
      add_stamp(hash, file);
    } else {
      hash.add(file.filename().string());
      add_contents(hash, file);
    }
  }
  hash.add("--povray");
  add_stamp(hash, resolve(povray_executable));
  hash.add("--library");
  for (const fs::path& file : files_of(library)) add_stamp(hash, file);
  return hash.hex();
}

std::optional<CachedPovrayRun> PovrayCache::fetch(const std::string& key, const fs::path& image) const {
  if (!enabled()) return std::nullopt;
  std::ifstream in(folder_ / (key + ".json"));
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    std::error_code e;
    fs::copy_file(folder_ / (key + ".png"), image, fs::copy_options::overwrite_existing, e);
    if (e) return std::nullopt;
    return CachedPovrayRun{j.at("seconds").get<double>(), j.at("peak_memory_kib").get<long>()};
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged entry is a miss
  }
}

void PovrayCache::store(const std::string& key, const fs::path& image, const CachedPovrayRun& run) const {
  if (!enabled()) return;
  std::error_code e;
  fs::create_directories(folder_, e);
  // The image first and the record last, each renamed into place: a reader
  // that finds the record finds a whole image (two runs may share a cache).
  char unique[64];
  std::snprintf(unique, sizeof unique, ".%ld.%lld", static_cast<long>(getpid()),
                static_cast<long long>(std::chrono::steady_clock::now().time_since_epoch().count()));
  const fs::path png = folder_ / (key + ".png"), record = folder_ / (key + ".json");
  fs::copy_file(image, png.string() + unique, fs::copy_options::overwrite_existing, e);
  if (e) return;
  fs::rename(png.string() + unique, png, e);
  {
    std::ofstream out(record.string() + unique);
    out << nlohmann::json{{"seconds", run.wall_seconds}, {"peak_memory_kib", run.peak_memory_kib}}.dump() << "\n";
    if (!out) return;
  }
  fs::rename(record.string() + unique, record, e);
}

}  // namespace vermeer::cli
