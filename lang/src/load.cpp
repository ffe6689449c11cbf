// The entry point: text to scene description.

#include <vermeer/lang/load.hpp>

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
    SceneBuilder builder(reporter, options.plugins);
    Evaluator evaluator(options, files, keywords, reporter, builder);
    evaluator.run_scene(file);
    description::Scene scene =
        builder.finish(evaluator.version(), evaluator.version_given(), evaluator.version_where());
    scene.main_file = name;
    result.scene = std::move(scene);
  } catch (const EvalFailure& failure) {
    reporter.diagnostics.push_back(failure.diagnostic);
  } catch (const std::exception& e) {
    Diagnostic d;
    d.message = std::string("internal error: ") + e.what();
    d.where.file = name;
    reporter.diagnostics.push_back(d);
  }
  result.diagnostics = std::move(reporter.diagnostics);
  return result;
}

/// Runs `work` on a thread with a large stack. Nesting is bounded by the
/// limits, but the bound times the parser's frames per level can exceed a
/// default 8 MiB stack; 512 MiB of address space (touched only as used)
/// makes every limit safe.
template <class Work>
void run_with_large_stack(Work& work) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, std::size_t{512} << 20);
  pthread_t thread;
  auto entry = [](void* p) -> void* {
    (*static_cast<Work*>(p))();
    return nullptr;
  };
  const int rc = pthread_create(&thread, &attr, entry, &work);
  pthread_attr_destroy(&attr);
  if (rc != 0) {
    work();  // no thread: run here
    return;
  }
  pthread_join(thread, nullptr);
}

LoadResult load_on_large_stack(std::string text, const std::string& name, const std::filesystem::path& path,
                               const LoadOptions& options) {
  LoadResult result;
  auto work = [&] { result = load(std::move(text), name, path, options); };
  run_with_large_stack(work);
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
  return load_on_large_stack(std::move(*text), file.string(), file, options);
}

LoadResult load_scene_text(std::string_view text, const std::string& name, const LoadOptions& options) {
  return load_on_large_stack(std::string(text), name, {}, options);
}

std::filesystem::path default_library_path() { return "/usr/share/povray-3.7/include"; }

}  // namespace vermeer::lang
