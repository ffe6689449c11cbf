#include "unit_collector.hpp"

#include <vermeer/kernel/error.hpp>

#include <cstdio>

namespace vermeer::cli {

UnitCollector::UnitCollector(const RenderCheckpoint& resumed) : collected_(resumed) {}

UnitCollector::~UnitCollector() {
  {
    std::lock_guard guard(mutex_);
    stopping_ = true;
  }
  stop_signal_.notify_all();
  if (saver_.joinable()) saver_.join();
}

void UnitCollector::take_own(const RenderCheckpoint& rendering, int unit) {
  // The unit's pixels are final and no other thread writes them, so they
  // can be read outside the lock; the bytes go in under it.
  const std::string bytes = unit_bytes(rendering, unit);
  std::lock_guard guard(mutex_);
  merge_unit_bytes(collected_, bytes, "a unit of rank 0");
  ++changes_;
}

void UnitCollector::take_remote(int rank, const std::string& bytes) noexcept {
  std::lock_guard guard(mutex_);
  try {
    merge_unit_bytes(collected_, bytes, "a unit from rank " + std::to_string(rank));
    ++changes_;
  } catch (const std::exception& e) {
    if (error_.empty()) error_ = e.what();
  }
}

void UnitCollector::save_every(std::chrono::milliseconds period, std::filesystem::path state, uint64_t fingerprint) {
  state_ = std::move(state);
  fingerprint_ = fingerprint;
  saver_ = std::thread([this, period] { save_loop(period); });
}

void UnitCollector::save_loop(std::chrono::milliseconds period) {
  std::unique_lock lock(mutex_);
  while (!stop_signal_.wait_for(lock, period, [this] { return stopping_; })) {
    if (changes_ == saved_changes_ || collected_.film.width() == 0) continue;
    try {
      write_checkpoint(collected_, fingerprint_, state_);
      saved_changes_ = changes_;
    } catch (const KernelError& e) {
      std::fprintf(stderr, "vermeer: warning: %s\n", e.what());
      return;  // said once; the render goes on without a periodic state
    }
  }
}

RenderCheckpoint UnitCollector::finish() {
  {
    std::lock_guard guard(mutex_);
    stopping_ = true;
  }
  stop_signal_.notify_all();
  if (saver_.joinable()) saver_.join();
  std::lock_guard guard(mutex_);
  if (!error_.empty()) throw KernelError(error_);
  return std::move(collected_);
}

}  // namespace vermeer::cli
