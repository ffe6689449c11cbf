#pragma once
// text → scene description → kernel scene → film → image: the one place
// where the language and the kernel meet.

#include "render_request.hpp"

#include <vermeer/kernel/image_output.hpp>
#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/kernel/renderer.hpp>
#include <vermeer/lang/load.hpp>

#include <filesystem>
#include <optional>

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

/// What every command that renders shares (vermeer sweep too): the plugins
/// from the request's folders and the built-in ones, the language's
/// options, the kernel's render options and the image's output options.
void load_request_plugins(PluginRegistry& registry, const RenderRequest& request, const PipelineContext& context);
lang::LoadOptions request_load_options(const RenderRequest& request, const PluginCatalog& catalog);
RenderOptions request_render_options(const RenderRequest& request, const std::optional<PixelRect>& region);
OutputOptions request_output_options(const RenderRequest& request, const description::Scene& scene);

int run_pipeline(const RenderRequest& request, PipelineMode mode, const PipelineContext& context);

/// `vermeer plugins`: list what loaded.
int list_plugins(const RenderRequest& request, const PipelineContext& context, bool markdown);

}  // namespace vermeer::cli
