#include "cluster/frame_sharing.hpp"

#include "pipeline.hpp"

#include <vermeer/kernel/error.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace vermeer::cli {
namespace {

/// What a stopped cluster job leaves unfinished, and which rank had each
/// unit in hand: with a rank lost, its units are the ones named.
void report_lost_units(const RenderCheckpoint& checkpoint, const Cluster& cluster, const PixelRect& region) {
  std::map<int, std::vector<int>> in_hand;
  int not_handed_out = 0;
  for (int u = 0; u < checkpoint.unit_count(); ++u) {
    if (checkpoint.finished[static_cast<size_t>(u)] || checkpoint.unit_rect(u).intersect(region).empty()) continue;
    const int owner = cluster.unit_owner(u);
    if (owner < 0) ++not_handed_out;
    else in_hand[owner].push_back(u);
  }
  std::fputs("vermeer: the job stopped;", stderr);
  for (const auto& [rank, units] : in_hand) {
    std::fprintf(stderr, " rank %d had tile%s", rank, units.size() > 1 ? "s" : "");
    for (int u : units) std::fprintf(stderr, " %d", u);
    std::fputs(";", stderr);
  }
  std::fprintf(stderr, " %d tile%s not handed out yet\n", not_handed_out, not_handed_out == 1 ? " was" : "s were");
}

}  // namespace

bool all_ranks_ready(Cluster& cluster, bool ready) {
  const std::vector<std::string> votes = cluster.gather(ready ? "1" : "0");
  bool all = true;
  for (const std::string& v : votes) all = all && v == "1";
  return cluster.broadcast(all ? 1 : 0) == 1;
}

FrameSharing::FrameSharing(Cluster& cluster, RenderCheckpoint& checkpoint, int threads,
                           const std::optional<SharedState>& state, RenderOptions& options)
    : cluster_(cluster), checkpoint_(checkpoint) {
  const int prefetch = 2 * (threads > 0 ? threads : 1);
  if (cluster.leader()) {
    collector_ = std::make_unique<UnitCollector>(checkpoint);
    cluster.units_begin(checkpoint.finished, prefetch,
                        [this](int rank, const std::string& bytes) { collector_->take_remote(rank, bytes); });
    options.unit_finished = [this](int unit) { collector_->take_own(checkpoint_, unit); };
    if (state)
      collector_->save_every(std::chrono::milliseconds(static_cast<long long>(state->every_seconds * 1000)),
                             state->path, state->fingerprint);
  } else {
    cluster.units_begin({}, prefetch, nullptr);
    options.unit_finished = [this](int unit) { cluster_.send_unit(unit_bytes(checkpoint_, unit)); };
  }
  options.next_unit = [this] { return cluster_.next_unit(); };
}

bool FrameSharing::finish(bool interrupted, const PixelRect& region) {
  if (!cluster_.leader()) {
    if (!interrupted) {
      cluster_.units_end();
      return true;
    }
    std::fflush(stderr);
    std::_Exit(kExitInterrupted);
  }
  if (interrupted) cluster_.units_stop();
  else cluster_.units_end();
  try {
    RenderCheckpoint collected = collector_->finish();
    if (collected.film.width() != 0) checkpoint_ = std::move(collected);  // else nothing was finished anywhere
  } catch (const KernelError& e) {
    std::fprintf(stderr, "vermeer: error: %s\n", e.what());
    cluster_.abort(kExitSceneError);
  }
  if (interrupted) report_lost_units(checkpoint_, cluster_, region);
  return false;
}

}  // namespace vermeer::cli
