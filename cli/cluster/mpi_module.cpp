// The MPI module (vermeer_mpi.so): the few collective operations a
// cluster render needs, over Open MPI's two-sided messages (its one-sided
// fetch-and-op waited forever on a busy target over shared memory).
// MPI_THREAD_SERIALIZED: the command line serialises its calls (render
// threads draw units under a lock), and rank 0's main thread makes none
// while its server thread answers.
#include "mpi_module_abi.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <deque>
#include <list>
#include <mutex>
#include <thread>
#include <vector>

namespace {

constexpr int kTagRequest = 1, kTagReply = 2, kTagDone = 3, kTagResult = 4;

// The unit service talks on a communicator of its own, so its any-tag
// receive never takes another message (a gather's) meant for rank 0.
MPI_Comm units_comm = MPI_COMM_NULL;

int init(int* rank, int* size) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) return 1;
  if (provided < MPI_THREAD_SERIALIZED) return 2;
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  MPI_Comm_dup(MPI_COMM_WORLD, &units_comm);
  return 0;
}

void finalize() {
  if (units_comm != MPI_COMM_NULL) MPI_Comm_free(&units_comm);
  MPI_Finalize();
}

void abort_all(int code) { MPI_Abort(MPI_COMM_WORLD, code); }

void barrier() { MPI_Barrier(MPI_COMM_WORLD); }

int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

/// Rank 0's queue: the next unit not finished already, and who has it.
class UnitQueue {
 public:
  void reset(const unsigned char* skip, long long count) {
    std::lock_guard guard(mutex_);
    skip_.assign(skip, skip + (skip ? count : 0));
    cursor_ = 0;
    owner_.clear();
  }
  long long hand_out(int rank) {
    std::lock_guard guard(mutex_);
    while (cursor_ < static_cast<long long>(skip_.size()) && skip_[static_cast<size_t>(cursor_)]) ++cursor_;
    const long long unit = cursor_++;
    if (unit < (1 << 26)) {  // the counter runs past the last unit once per render thread
      if (static_cast<long long>(owner_.size()) <= unit) owner_.resize(static_cast<size_t>(unit) + 1, -1);
      owner_[static_cast<size_t>(unit)] = rank;
    }
    return unit;
  }
  int owner(long long unit) {
    std::lock_guard guard(mutex_);
    return unit >= 0 && unit < static_cast<long long>(owner_.size()) ? owner_[static_cast<size_t>(unit)] : -1;
  }

 private:
  std::mutex mutex_;
  std::vector<unsigned char> skip_;
  long long cursor_ = 0;
  std::vector<int> owner_;
};

UnitQueue queue;
std::thread server;
std::atomic<bool> stopping{false};
vm_mpi_take_fn take_unit = nullptr;
void* take_context = nullptr;

/// Waits without spinning: Open MPI's blocking calls poll a core at full
/// speed, and the server thread shares rank 0's machine with its render
/// threads (on 2 cores, np 2 was no faster than np 1). A short sleep
/// between polls costs a unit at most ~0.1 ms of latency.
void pause_gently(int tries) {
  if (tries < 16) std::this_thread::yield();
  else std::this_thread::sleep_for(std::chrono::microseconds(50));
}

void wait_gently(MPI_Request& request, MPI_Status* status) {
  int flag = 0;
  for (int tries = 0;; ++tries) {
    MPI_Test(&request, &flag, status);
    if (flag) return;
    pause_gently(tries);
  }
}

/// Rank 0's server: answers requests and takes finished units until every
/// other rank is done, or until told to stop.
void serve(int others) {
  int done = 0, tries = 0;
  while (done < others && !stopping.load()) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, units_comm, &flag, &status);
    if (!flag) {
      pause_gently(tries++);
      continue;
    }
    tries = 0;
    const int from = status.MPI_SOURCE;
    if (status.MPI_TAG == kTagResult) {
      int size = 0;
      MPI_Get_count(&status, MPI_CHAR, &size);
      std::vector<char> bytes(static_cast<size_t>(size));
      MPI_Recv(bytes.data(), size, MPI_CHAR, from, kTagResult, units_comm, MPI_STATUS_IGNORE);
      if (take_unit) take_unit(take_context, from, bytes.data(), size);
      continue;
    }
    long long message = 0;
    MPI_Recv(&message, 1, MPI_LONG_LONG, from, status.MPI_TAG, units_comm, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kTagDone) {
      ++done;
      continue;
    }
    const long long value = queue.hand_out(from);
    MPI_Send(&value, 1, MPI_LONG_LONG, from, kTagReply, units_comm);
  }
}

// Another rank's side of the queue. A round trip to rank 0's server costs
// from tens of microseconds on a quiet machine to several milliseconds on
// a loaded one (bench/cluster_message.cpp): the server sleeps between
// polls and must be scheduled beside rank 0's render threads. Waiting for
// each answer made np 2 barely faster than np 1, so requests are kept in
// flight ahead of the render threads (`prefetch` of them), and finished
// units are sent without waiting for rank 0 to take them.
struct InFlightRequest {
  long long unit = 0;
  MPI_Request reply = MPI_REQUEST_NULL;
};
std::deque<InFlightRequest> in_flight;  // a deque keeps each answer's address
int prefetch = 1;

struct PendingSend {
  std::vector<char> bytes;
  MPI_Request request = MPI_REQUEST_NULL;
};
std::list<PendingSend> pending_sends;
constexpr size_t kMaxPendingSends = 64;  // then the oldest is waited for

void ask_for_unit() {
  InFlightRequest& slot = in_flight.emplace_back();
  MPI_Irecv(&slot.unit, 1, MPI_LONG_LONG, 0, kTagReply, units_comm, &slot.reply);
  const long long request = 0;
  MPI_Send(&request, 1, MPI_LONG_LONG, 0, kTagRequest, units_comm);
}

/// Frees the sends rank 0 has taken; with `all`, waits for every one.
void reap_sends(bool all) {
  for (auto it = pending_sends.begin(); it != pending_sends.end();) {
    int flag = 0;
    if (all) wait_gently(it->request, MPI_STATUS_IGNORE), flag = 1;
    else MPI_Test(&it->request, &flag, MPI_STATUS_IGNORE);
    it = flag ? pending_sends.erase(it) : std::next(it);
  }
}

void units_begin(const unsigned char* skip, long long count, int depth, vm_mpi_take_fn take, void* context) {
  MPI_Barrier(MPI_COMM_WORLD);
  if (world_rank() == 0) {
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    queue.reset(skip, count);
    take_unit = take;
    take_context = context;
    stopping = false;
    server = std::thread(serve, ranks - 1);
  } else {
    prefetch = depth > 0 ? depth : 1;
  }
}

// The server answers one rank's requests in the order they came and its
// counter only grows, so answers arrive in order, and once one is past
// the last unit every later one is too: no unit is left in flight unseen.
long long units_next() {
  if (world_rank() == 0) return queue.hand_out(0);
  while (static_cast<int>(in_flight.size()) < prefetch) ask_for_unit();
  wait_gently(in_flight.front().reply, MPI_STATUS_IGNORE);
  const long long unit = in_flight.front().unit;
  in_flight.pop_front();
  ask_for_unit();
  reap_sends(false);
  return unit;
}

void units_send(const char* data, long long size) {
  PendingSend& send = pending_sends.emplace_back();
  send.bytes.assign(data, data + size);
  MPI_Isend(send.bytes.data(), static_cast<int>(size), MPI_CHAR, 0, kTagResult, units_comm, &send.request);
  reap_sends(false);
  if (pending_sends.size() > kMaxPendingSends) {
    wait_gently(pending_sends.front().request, MPI_STATUS_IGNORE);
    pending_sends.pop_front();
  }
}

void units_end() {
  if (world_rank() == 0) {
    if (server.joinable()) server.join();
  } else {
    // Every answer still in flight is taken (the server serves until it
    // hears done), and every finished unit has reached rank 0.
    for (InFlightRequest& slot : in_flight) wait_gently(slot.reply, MPI_STATUS_IGNORE);
    in_flight.clear();
    reap_sends(true);
    const long long done = 0;
    MPI_Send(&done, 1, MPI_LONG_LONG, 0, kTagDone, units_comm);
  }
}

void units_stop() {
  stopping = true;
  if (server.joinable()) server.join();
}

int units_owner(long long unit) { return queue.owner(unit); }

int gather(const char* data, long long size, vm_mpi_take_fn take, void* context) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // Sizes first, then each rank's bytes to rank 0 in pieces below INT_MAX.
  std::vector<long long> sizes(static_cast<size_t>(ranks), 0);
  MPI_Gather(&size, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  constexpr long long kPiece = 1 << 30;
  if (rank != 0) {
    for (long long sent = 0; sent < size; sent += kPiece) {
      const int n = static_cast<int>(size - sent < kPiece ? size - sent : kPiece);
      MPI_Send(data + sent, n, MPI_CHAR, 0, 7, MPI_COMM_WORLD);
    }
    return 0;
  }
  take(context, 0, data, size);
  for (int r = 1; r < ranks; ++r) {
    std::vector<char> bytes(static_cast<size_t>(sizes[static_cast<size_t>(r)]));
    for (long long got = 0; got < sizes[static_cast<size_t>(r)]; got += kPiece) {
      const long long left = sizes[static_cast<size_t>(r)] - got;
      const int n = static_cast<int>(left < kPiece ? left : kPiece);
      MPI_Recv(bytes.data() + got, n, MPI_CHAR, r, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
    take(context, r, bytes.data(), static_cast<long long>(bytes.size()));
  }
  return 0;
}

void broadcast_int(int* value) { MPI_Bcast(value, 1, MPI_INT, 0, MPI_COMM_WORLD); }

const vm_mpi_api kApi = {VERMEER_MPI_ABI_VERSION, init,       finalize,   abort_all,   barrier,
                         units_begin,             units_next, units_send, units_end,   units_stop,
                         units_owner,             gather,     broadcast_int};

}  // namespace

extern "C" __attribute__((visibility("default"))) const vm_mpi_api* vermeer_mpi_api(void) { return &kApi; }
