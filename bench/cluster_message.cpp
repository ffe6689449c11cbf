// The per-message costs that feed docs/distributed.md's model, measured
// through the real MPI module (vermeer_mpi.so) rather than a bare MPI
// ping-pong, so the server thread's polling and backoff are included:
//   t_msg  - one unit request answered by rank 0's server (units_next),
//   t_unit_bytes - one finished unit's sums sent to rank 0 (units_send).
// Run: mpirun --oversubscribe -np 2 build/bench/bench_cluster_message [requests] [unit-pixels] [prefetch] [work-us]
#include "cluster/mpi_module_abi.h"

#include <dlfcn.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

std::atomic<long long> bytes_taken{0};

void take(void*, int, const char*, long long size) { bytes_taken += size; }

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const long long requests = argc > 1 ? std::atoll(argv[1]) : 20000;
  // 32 x 32 pixels of film sums: colour sum, sum of squares, alpha, count
  // (60 bytes a pixel, docs/distributed.md's gather term).
  const long long unit_pixels = argc > 2 ? std::atoll(argv[2]) : 32 * 32;
  // Requests kept in flight: 1 measures the round trip itself; more
  // measures what a rank's render threads wait per unit with prefetching.
  const int prefetch = argc > 3 ? std::atoi(argv[3]) : 1;
  // Render work between two requests (a busy loop, microseconds): with it
  // the figure is what a render thread waits, the latency prefetch hides.
  const double work_us = argc > 4 ? std::atof(argv[4]) : 0.0;
  void* module = dlopen(VERMEER_MPI_MODULE_PATH, RTLD_NOW | RTLD_LOCAL);
  if (!module) {
    std::fprintf(stderr, "cannot load %s: %s\n", VERMEER_MPI_MODULE_PATH, dlerror());
    return 1;
  }
  auto entry = reinterpret_cast<vm_mpi_entry_fn>(dlsym(module, VERMEER_MPI_ENTRY));
  const vm_mpi_api* mpi = entry ? entry() : nullptr;
  if (!mpi || mpi->abi_version != VERMEER_MPI_ABI_VERSION) {
    std::fprintf(stderr, "the MPI module's interface does not match\n");
    return 1;
  }
  int rank = 0, size = 1;
  if (mpi->init(&rank, &size) != 0) return 1;
  if (size < 2) {
    std::fprintf(stderr, "run under mpirun with at least 2 processes\n");
    mpi->finalize();
    return 1;
  }
  // One "frame" whose units never run out: rank 0 only serves.
  const long long count = 1LL << 40;
  mpi->units_begin(nullptr, count, prefetch, take, nullptr);
  if (rank == 1) {
    for (int i = 0; i < 200; ++i) mpi->units_next();  // warm the path up
    double waited = 0.0;
    for (long long i = 0; i < requests; ++i) {
      const auto asked = std::chrono::steady_clock::now();
      mpi->units_next();
      waited += seconds_since(asked);
      const auto working = std::chrono::steady_clock::now();
      while (seconds_since(working) * 1e6 < work_us) {
      }
    }
    const double t_msg = waited / static_cast<double>(requests);

    // Sends do not wait for rank 0, so the time runs until units_end has
    // seen every one taken (and the few answers still in flight).
    std::vector<char> unit(static_cast<size_t>(unit_pixels * 60), 1);
    const int sends = 500;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < sends; ++i) mpi->units_send(unit.data(), static_cast<long long>(unit.size()));
    mpi->units_end();
    const double t_send = seconds_since(start) / sends;
    std::printf("ranks %d\nwait per unit request (%d in flight, %.0f us of work between): %.2f us over %lld requests\n"
                "per unit sent (%lld pixels, %zu bytes): %.2f us, %.0f MB/s\n",
                size, prefetch, work_us, t_msg * 1e6, requests, unit_pixels, unit.size(), t_send * 1e6,
                static_cast<double>(unit.size()) / t_send / 1e6);
  } else {
    mpi->units_end();
  }
  mpi->finalize();
  return 0;
}
