#pragma once
// The processes of one render: a cluster of one, or - when `vermeer` was
// started by mpirun - every MPI rank, through the MPI module. Every rank
// parses and builds the scene; the units of each frame are drawn from one
// shared counter (dynamic: a fast rank simply draws more), and rank 0
// gathers the finished units and writes the image. The units do not
// depend on who renders them, so the image is the same for any number
// of ranks.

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

  /// Collective, around one frame's render: the shared unit counter
  /// starts at 0, and next_unit() draws from it until units_end().
  void units_begin();
  void units_end();
  /// The next unit of this frame, drawn from the shared counter
  /// (thread-safe; one MPI call at a time).
  int next_unit();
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
  int rank_ = 0, size_ = 1;
};

}  // namespace vermeer::cli
