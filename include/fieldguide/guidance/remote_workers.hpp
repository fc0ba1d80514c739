// Workers in other processes: MPI ranks, or any transport that can carry a
// task index one way and one line of text back. generate_field
// (FieldOptions::workers) and evaluate_law (LawEvaluationOptions::workers)
// hand each worker one task at a time (an extremal, a Monte Carlo trial) and
// give the next to whichever worker answers first, so slow tasks do not hold
// up the rest; each worker runs serve_field or serve_law_evaluation with the
// same inputs. Neither side knows what the tasks are nor the transport: the
// command line provides MPI's (docs/distributed.md).
#pragma once

#include <optional>
#include <string>

namespace fieldguide {

/// The coordinator's view of its workers.
class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  /// How many workers there are (at least 1).
  virtual int size() const = 0;
  /// Gives worker `worker` (0 ≤ worker < size()) task `task`; it has none in hand.
  virtual void assign(int worker, int task) = 0;
  /// One finished task: who solved it, which, and its result line.
  struct Result {
    int worker = 0;
    int task = 0;
    std::string payload;
  };
  /// Blocks until some worker answers. Throws Error when the transport fails.
  virtual Result receive() = 0;
  /// Tells worker `worker` that no task follows (it has none in hand).
  virtual void release(int worker) = 0;
};

/// A worker's view of its coordinator.
class TaskSource {
 public:
  virtual ~TaskSource() = default;
  /// The next task, or nullopt once released.
  virtual std::optional<int> next() = 0;
  /// Sends the result line of `task` (no '\n' in it).
  virtual void reply(int task, const std::string& payload) = 0;
};

}  // namespace fieldguide
