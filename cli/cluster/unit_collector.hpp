#pragma once
// Rank 0's copy of every finished unit of a frame shared across a cluster:
// its own units as its render threads finish them, the other ranks' as
// they arrive. Written to the render state now and then, so a job that
// dies (a rank lost, the whole job killed) leaves a state from which
// `+C` / `--resume` renders only what was not finished.

#include <vermeer/kernel/render_checkpoint.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

namespace vermeer::cli {

class UnitCollector {
 public:
  /// Starts from the units `resumed` holds (a state being continued; may
  /// have no film yet).
  explicit UnitCollector(const RenderCheckpoint& resumed);
  ~UnitCollector();
  UnitCollector(const UnitCollector&) = delete;
  UnitCollector& operator=(const UnitCollector&) = delete;

  /// Rank 0's own unit, final in `rendering` (called from its render thread).
  void take_own(const RenderCheckpoint& rendering, int unit);
  /// Another rank's finished unit (called from the server thread; never
  /// throws: a damaged unit is remembered and reported by finish()).
  void take_remote(int rank, const std::string& bytes) noexcept;

  /// Writes the state every `period` while anything new has arrived, on a
  /// thread of its own, until finish().
  void save_every(std::chrono::milliseconds period, std::filesystem::path state, uint64_t fingerprint);

  /// Stops saving and hands over everything collected. Throws KernelError
  /// when a rank sent a unit that could not be taken.
  RenderCheckpoint finish();

 private:
  void save_loop(std::chrono::milliseconds period);

  std::mutex mutex_;
  RenderCheckpoint collected_;
  std::uint64_t changes_ = 0, saved_changes_ = 0;
  std::string error_;

  std::filesystem::path state_;
  std::uint64_t fingerprint_ = 0;
  std::condition_variable stop_signal_;
  bool stopping_ = false;
  std::thread saver_;
};

}  // namespace vermeer::cli
