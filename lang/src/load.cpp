// The entry point: text to scene description.

#include <vermeer/lang/load.hpp>
#include <vermeer/sanitizers.hpp>

#include "evaluator.hpp"
#include "keywords.hpp"
#include "reporter.hpp"
#include "scene_builder.hpp"
#include "source_files.hpp"

#include <pthread.h>

#include <exception>

namespace vermeer::lang {
namespace {

LoadResult load(std::string text, const std::string& name, const std::filesystem::path& path,
                const LoadOptions& options) {
  LoadResult result;
  SourceFiles files;
  Reporter reporter(files);
  try {
    const KeywordTable keywords(options.plugins);
    const int file = files.add(name, path, std::move(text));
    SceneBuilder builder(reporter, options.plugins, options.limits.elements);
    Evaluator evaluator(options, files, keywords, reporter, builder);
    evaluator.run_scene(file);
    // Without #version the warning about gamma points at the scene's start.
    const SourceLocation version_where =
        evaluator.version_given() ? evaluator.version_where() : SourceLocation{name, 1, 1};
    description::Scene scene = builder.finish(evaluator.version(), evaluator.version_given(), version_where);
    scene.main_file = name;
    result.scene = std::move(scene);
  } catch (const EvalFailure& failure) {
    reporter.diagnostics.push_back(failure.diagnostic);
  } catch (const std::bad_alloc&) {
    // What the element limit does not catch: many values that are each
    // within it. A clear message, not a crash.
    Diagnostic d;
    d.message = "out of memory while evaluating the scene";
    d.where.file = name;
    reporter.diagnostics.push_back(d);
  } catch (const std::exception& e) {
    Diagnostic d;
    d.message = std::string("internal error: ") + e.what();
    d.where.file = name;
    reporter.diagnostics.push_back(d);
  }
  result.diagnostics = std::move(reporter.diagnostics);
  result.source_digest = files.digest();
  return result;
}

/// How many times a level of recursion's stack a build needs: a macro call
/// takes under 16 kB in a normal build and 95-126 kB under AddressSanitizer
/// at -O1 (measured: R(N) recursion on a 1.9 GB stack overflows between
/// N = 15,000 and 20,000).
constexpr double kStackPerLevelScale = kAddressSanitizer ? 16.0 : 1.0;

/// The stack a load needs for its limits: recursion the scene drives is
/// bounded by them, and each level of nesting, macro call or include costs
/// at most this much stack (measured with room to spare). Address space
/// is only touched as used.
std::size_t stack_for(const Limits& l) {
  const double per_levels = 4096.0 * l.nesting_depth + 16384.0 * l.macro_depth + 65536.0 * l.include_depth;
  const double bytes = 256.0 * (1 << 20) + kStackPerLevelScale * per_levels;
  return static_cast<std::size_t>(bytes);
}

/// The most stack a load may ask for; limits that need more are refused.
constexpr std::size_t kMaxStack = std::size_t{16} << 30;

/// Runs `work` on a thread with the stack the limits need, so no limit
/// the command line allows can overflow it.
template <class Work>
bool run_with_large_stack(Work& work, std::size_t stack) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, stack);
  pthread_t thread;
  auto entry = [](void* p) -> void* {
    (*static_cast<Work*>(p))();
    return nullptr;
  };
  const int rc = pthread_create(&thread, &attr, entry, &work);
  pthread_attr_destroy(&attr);
  // No thread with that stack: refuse rather than risk a smaller one.
  if (rc != 0) return false;
  pthread_join(thread, nullptr);
  return true;
}

LoadResult load_on_large_stack(std::string text, const std::string& name, const std::filesystem::path& path,
                               const LoadOptions& options) {
  LoadResult result;
  const std::size_t stack = stack_for(options.limits);
  if (stack > kMaxStack) {
    Diagnostic d;
    d.message = "the limits asked for (nesting, macro depth, include depth) need more than 16 GiB of stack; lower them";
    d.where.file = name;
    result.diagnostics.push_back(d);
    return result;
  }
  auto work = [&] { result = load(std::move(text), name, path, options); };
  if (!run_with_large_stack(work, stack)) {
    Diagnostic d;
    d.message = "cannot start the parser with a " + std::to_string(stack >> 20) + " MiB stack; lower the limits";
    d.where.file = name;
    result.diagnostics.push_back(d);
  }
  return result;
}

}  // namespace

LoadResult load_scene(const std::filesystem::path& file, const LoadOptions& options) {
  auto text = SourceFiles::read(file);
  if (!text) {
    LoadResult result;
    Diagnostic d;
    d.message = "cannot open scene file '" + file.string() + "'";
    d.where.file = file.string();
    result.diagnostics.push_back(d);
    return result;
  }
  // POV-Ray renders an empty file as a black image with a warning; a file
  // with nothing in it is far more often a failed download or a wrong name.
  if (text->find_first_not_of(" \t\r\n") == std::string::npos) {
    LoadResult result;
    Diagnostic d;
    d.message = "the scene file is empty";
    d.where = {file.string(), 1, 1};
    result.diagnostics.push_back(d);
    return result;
  }
  return load_on_large_stack(std::move(*text), file.string(), file, options);
}

LoadResult load_scene_text(std::string_view text, const std::string& name, const LoadOptions& options) {
  return load_on_large_stack(std::string(text), name, {}, options);
}

std::filesystem::path default_library_path() { return "/usr/share/povray-3.7/include"; }

}  // namespace vermeer::lang
