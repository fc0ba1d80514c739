// Runs independent tasks serially, on threads, or in forked worker processes,
// knowing nothing of what the tasks compute: the field of extremals hands it
// its extremals (collocation in processes, because IPOPT with Debian's MUMPS
// is not thread-safe; shooting on threads). Internal to the library.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace fieldguide {
class RemoteWorkers;
}

namespace fieldguide::detail {

enum class Executor {
  Serial,     ///< in the calling thread, in the given order
  Threads,    ///< `workers` threads sharing the caller's memory
  Processes,  ///< `workers` forked processes; only the returned payload comes back
};

/// Runs work(task) for every task on `workers` workers (at most one per
/// task) and calls done(task, payload) in the calling process, one call at a
/// time, as each task finishes. Serially and on threads, work may write its
/// results in place and return an empty payload; in processes the payload
/// (one line: no '\n') is all that returns, through a pipe.
///
/// Errors: the first exception of work or done is rethrown once every worker
/// has stopped (workers stop taking tasks after it); a worker process that
/// throws, dies or is killed becomes an Error naming what happened.
void run_tasks(const std::vector<int>& tasks, int workers, Executor executor,
               const std::function<std::string(int)>& work,
               const std::function<void(int, const std::string&)>& done);

/// The same on workers elsewhere (RemoteWorkers: another process computes
/// each payload): one task per worker at a time, the next to whichever
/// answers first, done(task, payload) here as each answer arrives; every
/// worker is released at the end, also when there are no tasks. An exception
/// of done is rethrown at once (the transport's owner then ends the job).
void run_remote(const std::vector<int>& tasks, RemoteWorkers& workers,
                const std::function<void(int, const std::string&)>& done);

}  // namespace fieldguide::detail
