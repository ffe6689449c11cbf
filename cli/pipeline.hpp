#pragma once
// text → scene description → kernel scene → film → image: the one place
// where the language and the kernel meet.

#include "render_request.hpp"

#include <filesystem>

namespace vermeer::cli {

/// Exit codes, as README documents them.
enum ExitCode : int { kExitOk = 0, kExitSceneError = 1, kExitUsage = 2, kExitInterrupted = 130 };

enum class PipelineMode {
  Render,  ///< everything, and write the image
  Check,   ///< parse, evaluate and build; no render
  Plan,    ///< as Check, then print the effect plan
};

struct PipelineContext {
  std::filesystem::path executable;  ///< for the plugin search path
};

int run_pipeline(const RenderRequest& request, PipelineMode mode, const PipelineContext& context);

/// `vermeer plugins`: list what loaded.
int list_plugins(const RenderRequest& request, const PipelineContext& context, bool markdown);

}  // namespace vermeer::cli
