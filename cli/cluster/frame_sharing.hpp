#pragma once
// One frame's units shared between the ranks of a cluster job (mpirun):
// rank 0 hands the units out and collects every other rank's finished
// ones as they arrive, keeping the render state on disk now and then so a
// job that loses a rank can be continued with +C; the other ranks draw
// units and send each one back as soon as it is done.

#include "cluster/cluster.hpp"
#include "cluster/unit_collector.hpp"

#include <vermeer/kernel/render_checkpoint.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

namespace vermeer::cli {

/// Collective: whether every rank got this far (one rank's error stops
/// all, rather than leaving the others waiting in the render's collectives).
bool all_ranks_ready(Cluster& cluster, bool ready);

/// Where rank 0 keeps the render state while the frame renders.
struct SharedState {
  std::filesystem::path path;
  std::uint64_t fingerprint = 0;
  double every_seconds = 10.0;
};

class FrameSharing {
 public:
  /// Collective, before the render: sets `options` to draw units from the
  /// cluster and hand each finished one on. `checkpoint` is the frame's
  /// render state (on rank 0, with what a resumed state had finished);
  /// `threads` the render threads of this rank (it keeps two requests in
  /// flight for each); `state`, when given, is kept up to date by rank 0.
  FrameSharing(Cluster& cluster, RenderCheckpoint& checkpoint, int threads, const std::optional<SharedState>& state,
               RenderOptions& options);
  FrameSharing(const FrameSharing&) = delete;
  FrameSharing& operator=(const FrameSharing&) = delete;

  /// Collective, after the render. Another rank waits until rank 0 has
  /// everything it sent and returns true: its part is done. Interrupted,
  /// it leaves the process at once (mpirun stops every rank when one
  /// dies; leaving without MPI_Finalize waits for no one). Rank 0 returns
  /// false with every rank's units in `checkpoint` and, interrupted, says
  /// which rank had each tile not finished.
  bool finish(bool interrupted, const PixelRect& region);

 private:
  Cluster& cluster_;
  RenderCheckpoint& checkpoint_;
  std::unique_ptr<UnitCollector> collector_;
};

}  // namespace vermeer::cli
