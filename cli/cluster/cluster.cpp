#include "cluster.hpp"

#include "mpi_module_abi.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace vermeer::cli {

namespace fs = std::filesystem;

struct Cluster::Module {
  void* handle = nullptr;
  const vm_mpi_api* api = nullptr;
  std::mutex lock;  // MPI_THREAD_SERIALIZED: one call at a time
};

namespace {

bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

/// Beside the plugins' library folder when installed, in the build tree's
/// lib/ otherwise.
std::vector<fs::path> module_candidates() {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((self.parent_path() / VERMEER_MPI_FROM_BIN).lexically_normal());
  out.emplace_back(VERMEER_MPI_BUILD_PATH);
  return out;
}

}  // namespace

Cluster::Cluster() {
  if (!launched_by_mpirun()) return;
  module_ = std::make_unique<Module>();
  std::string tried;
  for (const fs::path& candidate : module_candidates()) {
    module_->handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (module_->handle) break;
    tried += "\n  " + candidate.string() + ": " + dlerror();
  }
  if (!module_->handle)
    throw std::runtime_error("started by mpirun, but this vermeer was built without its MPI module "
                             "(install libopenmpi-dev and build again)" + tried);
  auto entry = reinterpret_cast<vm_mpi_entry_fn>(dlsym(module_->handle, VERMEER_MPI_ENTRY));
  module_->api = entry ? entry() : nullptr;
  if (!module_->api || module_->api->abi_version != VERMEER_MPI_ABI_VERSION)
    throw std::runtime_error("the MPI module is of another version of vermeer");
  if (module_->api->init(&rank_, &size_) != 0) throw std::runtime_error("MPI could not be started");
}

Cluster::~Cluster() {
  if (module_ && module_->api) module_->api->finalize();
  // The module stays loaded: Open MPI's own threads may still run in it.
}

void Cluster::units_begin(const std::vector<unsigned char>& finished, int prefetch, UnitTaker take) {
  if (!module_) return;
  take_ = std::move(take);
  module_->api->units_begin(
      finished.empty() ? nullptr : finished.data(), static_cast<long long>(finished.size()), prefetch,
      [](void* context, int rank, const char* data, long long size) {
        auto& taker = *static_cast<UnitTaker*>(context);
        if (taker) taker(rank, std::string(data, static_cast<size_t>(size)));
      },
      &take_);
}

void Cluster::units_end() {
  if (module_) module_->api->units_end();
}

void Cluster::units_stop() {
  if (module_ && leader()) module_->api->units_stop();
}

int Cluster::next_unit() {
  if (!module_) return -1;
  std::lock_guard guard(module_->lock);
  return static_cast<int>(module_->api->units_next());
}

void Cluster::send_unit(const std::string& bytes) {
  if (!module_ || leader()) return;
  std::lock_guard guard(module_->lock);
  module_->api->units_send(bytes.data(), static_cast<long long>(bytes.size()));
}

int Cluster::unit_owner(int unit) const {
  if (!module_ || !leader()) return -1;
  return module_->api->units_owner(unit);
}

std::vector<std::string> Cluster::gather(const std::string& mine) {
  if (!module_) return {mine};
  std::vector<std::string> all(static_cast<size_t>(size_));
  module_->api->gather(
      mine.data(), static_cast<long long>(mine.size()),
      [](void* context, int rank, const char* data, long long size) {
        (*static_cast<std::vector<std::string>*>(context))[static_cast<size_t>(rank)].assign(data,
                                                                                          static_cast<size_t>(size));
      },
      &all);
  if (!leader()) all.clear();
  return all;
}

int Cluster::broadcast(int value) {
  if (module_) module_->api->broadcast_int(&value);
  return value;
}

void Cluster::barrier() {
  if (module_) module_->api->barrier();
}

void Cluster::abort(int code) {
  if (module_) module_->api->abort(code);
  std::exit(code);
}

}  // namespace vermeer::cli
