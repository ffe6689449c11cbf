// How well the ways of sharing a frame's units between processes balance
// the work, on measured unit costs. The scene is rendered once in one
// thread, timing every unit (RenderOptions::unit_finished); then the
// schedules are simulated for N workers with those costs and a cost per
// message to rank 0:
//
//   queue        rank 0's master queue, as vermeer does (each worker asks
//                for the next unit when it finishes one: one round trip each)
//   strips       static: N contiguous runs of units (POV-Ray users' +SR/+ER strips)
//   interleaved  static: unit u to worker u mod N
//   stealing     each worker starts with a contiguous run; an idle one
//                takes half of the largest run left (one round trip per steal)
//
// and printed as efficiency: the ideal time (all work / N) over the time
// the last worker finishes.
//
//   build/bench/bench_cluster_balance [--message-us M] [+W w +H h] scene.pov

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/kernel/render_checkpoint.hpp>
#include <vermeer/kernel/renderer.hpp>
#include <vermeer/lang/diagnostic.hpp>
#include <vermeer/lang/load.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <string>
#include <vector>

namespace {

using Costs = std::vector<double>;  // seconds per unit, in unit order

double total(const Costs& c) { return std::accumulate(c.begin(), c.end(), 0.0); }

/// The master queue: units in order, each to the worker that is free first.
double queue_makespan(const Costs& costs, int workers, double message) {
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (int w = 0; w < workers; ++w) free_at.push(0.0);
  double end = 0;
  for (double c : costs) {
    const double t = free_at.top() + message + c;
    free_at.pop();
    free_at.push(t);
    end = std::max(end, t);
  }
  return end;
}

double strips_makespan(const Costs& costs, int workers) {
  const size_t n = costs.size();
  double end = 0;
  for (int w = 0; w < workers; ++w) {
    const size_t from = n * static_cast<size_t>(w) / static_cast<size_t>(workers);
    const size_t to = n * static_cast<size_t>(w + 1) / static_cast<size_t>(workers);
    end = std::max(end, std::accumulate(costs.begin() + static_cast<long>(from), costs.begin() + static_cast<long>(to), 0.0));
  }
  return end;
}

double interleaved_makespan(const Costs& costs, int workers) {
  std::vector<double> load(static_cast<size_t>(workers), 0.0);
  for (size_t u = 0; u < costs.size(); ++u) load[u % static_cast<size_t>(workers)] += costs[u];
  return *std::max_element(load.begin(), load.end());
}

/// Work stealing, simulated event by event: a worker runs its own run of
/// units front to back; when it has none left it takes the back half of
/// the largest run another worker still has (one round trip), and stops
/// when no run has two units left.
double stealing_makespan(const Costs& costs, int workers, double message) {
  struct Run { size_t from, to; };
  const size_t n = costs.size(), count = static_cast<size_t>(workers);
  std::vector<Run> runs(count);
  for (size_t w = 0; w < count; ++w) runs[w] = {n * w / count, n * (w + 1) / count};
  std::vector<double> clock(count, 0.0);
  std::vector<bool> stopped(count, false);
  double end = 0;
  for (size_t active = count; active > 0;) {
    // The worker whose clock is earliest acts next.
    size_t w = count;
    for (size_t i = 0; i < count; ++i)
      if (!stopped[i] && (w == count || clock[i] < clock[w])) w = i;
    Run& mine = runs[w];
    if (mine.from < mine.to) {
      clock[w] += costs[mine.from++];
      continue;
    }
    size_t victim = w;
    for (size_t i = 0; i < count; ++i)
      if (runs[i].to - runs[i].from > runs[victim].to - runs[victim].from) victim = i;
    const size_t left = runs[victim].to - runs[victim].from;
    if (left < 2) {
      stopped[w] = true;
      --active;
      end = std::max(end, clock[w]);
      continue;
    }
    const size_t half = left / 2;
    mine = {runs[victim].to - half, runs[victim].to};
    runs[victim].to -= half;
    clock[w] += message;
  }
  return end;
}

}  // namespace

int main(int argc, char** argv) {
  double message_us = 20;
  int width = 320, height = 240;
  std::string scene;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--message-us" && i + 1 < argc) message_us = std::atof(argv[++i]);
    else if (a.rfind("+W", 0) == 0) width = std::atoi(a.c_str() + 2);
    else if (a.rfind("+H", 0) == 0) height = std::atoi(a.c_str() + 2);
    else scene = a;
  }
  if (scene.empty()) {
    std::fputs("usage: bench_cluster_balance [--message-us M] [+Ww +Hh] scene.pov\n", stderr);
    return 2;
  }
  vermeer::PluginRegistry registry;
  registry.load_directory(std::filesystem::absolute(argv[0]).parent_path().parent_path() / "plugins");
  vermeer::lang::LoadOptions load;
  load.plugins = &registry.catalog();
  load.library_paths.push_back(vermeer::lang::default_library_path());
  load.image_width = width;
  load.image_height = height;
  load.console = [](const std::string&) {};
  const auto loaded = vermeer::lang::load_scene(scene, load);
  if (!loaded.ok()) {
    for (const auto& d : loaded.diagnostics) std::fputs(vermeer::lang::format(d).c_str(), stderr);
    return 1;
  }
  vermeer::RenderOptions options;
  options.width = width;
  options.height = height;
  options.threads = 1;
  const auto built = vermeer::build_scene(*loaded.scene, registry, options);
  vermeer::RenderCheckpoint checkpoint;
  Costs costs;
  std::vector<int> order;
  auto last = std::chrono::steady_clock::now();
  options.unit_finished = [&](int unit) {
    const auto now = std::chrono::steady_clock::now();
    order.push_back(unit);
    costs.push_back(std::chrono::duration<double>(now - last).count());
    last = now;
  };
  vermeer::RenderStatistics stats;
  last = std::chrono::steady_clock::now();
  built->render(options, stats, checkpoint);
  // One thread renders the units in index order; keep the costs by unit.
  Costs by_unit(static_cast<size_t>(checkpoint.unit_count()), 0.0);
  for (size_t i = 0; i < order.size(); ++i) by_unit[static_cast<size_t>(order[i])] = costs[i];

  const double all = total(by_unit);
  const auto [cheapest, dearest] = std::minmax_element(by_unit.begin(), by_unit.end());
  std::printf("%s at %dx%d: %zu units, %.3f s in all, unit cost %.2f ms to %.2f ms (mean %.2f ms); message %.0f us\n",
              scene.c_str(), width, height, by_unit.size(), all, *cheapest * 1e3, *dearest * 1e3,
              all / static_cast<double>(by_unit.size()) * 1e3, message_us);
  std::printf("%8s %10s %10s %12s %10s\n", "workers", "queue", "strips", "interleaved", "stealing");
  const double message = message_us * 1e-6;
  for (int n : {2, 4, 8, 16, 32, 64, 100}) {
    const double ideal = all / n;
    std::printf("%8d %9.1f%% %9.1f%% %11.1f%% %9.1f%%\n", n, 100 * ideal / queue_makespan(by_unit, n, message),
                100 * ideal / strips_makespan(by_unit, n), 100 * ideal / interleaved_makespan(by_unit, n),
                100 * ideal / stealing_makespan(by_unit, n, message));
  }
  return 0;
}
