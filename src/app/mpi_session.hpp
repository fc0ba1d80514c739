// The command line under mpirun: rank 0 coordinates (it runs the command and
// writes its files), every other rank is a worker that solves the tasks rank
// 0 hands it (docs/distributed.md). Started only when a launcher started the
// process with more than one rank; otherwise the command runs as always.
#pragma once

#include <memory>

#include "fieldguide/guidance/remote_workers.hpp"

namespace fieldguide::app {

class MpiSession {
 public:
  /// A session when this process is one of several ranks a launcher
  /// (mpirun, srun) started; nullptr when it runs alone. Throws Error when
  /// launched with several ranks but built without MPI, since every rank
  /// would then run the whole command and write the same files.
  static std::unique_ptr<MpiSession> start_if_launched();
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool coordinator() const { return rank_ == 0; }
  /// Rank 0: ranks 1 .. size−1 as workers.
  RemoteWorkers& workers();
  /// Ranks > 0: the tasks rank 0 sends.
  TaskSource& tasks();
  /// Ends every rank of the job (MPI_Abort; mpirun reports it): after an
  /// error on one rank the others may wait for messages that never come.
  /// Print the error first.
  [[noreturn]] void abort_job();

 private:
  MpiSession(int rank, int size);
  int rank_ = 0, size_ = 1;
  std::unique_ptr<RemoteWorkers> workers_;
  std::unique_ptr<TaskSource> tasks_;
};

/// True when a launcher started this process as one of several ranks
/// (Open MPI's, MPICH's or Slurm's environment says so).
bool launched_with_several_ranks();

}  // namespace fieldguide::app
