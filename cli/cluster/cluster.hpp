#pragma once
// The processes of one render: a cluster of one, or - when `vermeer` was
// started by mpirun - every MPI rank, through the MPI module. Every rank
// parses and builds the scene; the units of each frame are handed out by
// rank 0 one at a time (dynamic: a fast rank simply draws more), each
// rank sends every unit to rank 0 as soon as it is finished, and rank 0
// writes the image. The units do not depend on who renders them, so the
// image is the same for any number of ranks; and rank 0 always holds
// every finished unit, so a job that loses a rank loses only the units
// that rank had in hand.

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vermeer::cli {

class Cluster {
 public:
  /// Joins the MPI job when this process was launched as one of its ranks
  /// (Open MPI's OMPI_COMM_WORLD_SIZE, or PMIX_RANK, in the environment);
  /// otherwise a cluster of one. Throws std::runtime_error when launched
  /// by mpirun but the MPI module is not there.
  Cluster();
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool leader() const { return rank_ == 0; }
  bool distributed() const { return size_ > 1; }

  /// Receives, on rank 0's server thread, each unit another rank finished.
  using UnitTaker = std::function<void(int rank, const std::string& bytes)>;

  /// Collective, around one frame's render: rank 0 hands out the units
  /// not marked in `finished` (rank 0's; may be empty), and next_unit()
  /// draws from them until units_end(). On rank 0 `take` receives the
  /// other ranks' finished units as they arrive. Other ranks keep
  /// `prefetch` requests in flight (about two per render thread hides a
  /// round trip as long as a unit takes longer than half of one).
  void units_begin(const std::vector<unsigned char>& finished, int prefetch, UnitTaker take);
  void units_end();
  /// Rank 0: stops serving units at once (the job is ending); then only
  /// abort() is left to call.
  void units_stop();
  /// The next unit of this frame (thread-safe; one MPI call at a time).
  int next_unit();
  /// Not rank 0: a finished unit's bytes to rank 0 (thread-safe).
  void send_unit(const std::string& bytes);
  /// Rank 0: the rank unit u was handed to, -1 if none.
  int unit_owner(int unit) const;
  /// Collective: every rank's bytes; on rank 0 indexed by rank, elsewhere empty.
  std::vector<std::string> gather(const std::string& mine);
  /// Collective: rank 0's value on every rank.
  int broadcast(int value);
  void barrier();
  /// Ends every rank of the job with `code`.
  [[noreturn]] void abort(int code);

 private:
  struct Module;
  std::unique_ptr<Module> module_;
  UnitTaker take_;
  int rank_ = 0, size_ = 1;
};

}  // namespace vermeer::cli
