// In-process stand-in for MPI ranks, shared by the tests of remote workers.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fieldguide/guidance/remote_workers.hpp"

namespace fieldguide::testing {

// Workers on threads of this process behind the RemoteWorkers interface, as
// MPI ranks are behind it: each runs `serve` (serve_field,
// serve_law_evaluation) with its own TaskSource. One serves at a time, and
// only once the coordinator has handed out its first task (until then the
// coordinator may itself run collocation, a field's nominal say, and IPOPT
// with Debian's MUMPS is not thread-safe), so the first takes most tasks and
// the others theirs only once it is released: the scheduling is dynamic.
class LoopbackWorkers final : public fieldguide::RemoteWorkers {
 public:
  LoopbackWorkers(int count, std::function<void(fieldguide::TaskSource&)> serve)
      : serve_(std::move(serve)), inbox_(count) {
    for (int w = 0; w < count; ++w)
      threads_.emplace_back([this, w] {
        {
          std::unique_lock<std::mutex> lock(mutex_);
          ready_.wait(lock, [this] { return started_; });
        }
        const std::lock_guard<std::mutex> one_at_a_time(serving_);
        Source source(*this, w);
        serve_(source);
      });
  }
  ~LoopbackWorkers() override {
    for (std::thread& t : threads_) t.join();
  }
  int size() const override { return static_cast<int>(inbox_.size()); }
  void assign(int worker, int task) override { post(worker, task); }
  void release(int worker) override { post(worker, -1); }
  Result receive() override {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [this] { return !results_.empty(); });
    Result r = std::move(results_.back());
    results_.pop_back();
    return r;
  }

 private:
  struct Source final : fieldguide::TaskSource {
    Source(LoopbackWorkers& owner, int worker) : owner_(owner), worker_(worker) {}
    std::optional<int> next() override {
      std::unique_lock<std::mutex> lock(owner_.mutex_);
      owner_.ready_.wait(lock, [this] { return !owner_.inbox_[worker_].empty(); });
      const int task = owner_.inbox_[worker_].front();
      owner_.inbox_[worker_].erase(owner_.inbox_[worker_].begin());
      if (task < 0) return std::nullopt;
      return task;
    }
    void reply(int task, const std::string& payload) override {
      const std::lock_guard<std::mutex> lock(owner_.mutex_);
      owner_.results_.push_back({worker_, task, payload});
      owner_.ready_.notify_all();
    }
    LoopbackWorkers& owner_;
    int worker_;
  };
  void post(int worker, int task) {
    const std::lock_guard<std::mutex> lock(mutex_);
    started_ = true;  // the coordinator is done with its own solves
    inbox_[worker].push_back(task);
    ready_.notify_all();
  }
  std::function<void(fieldguide::TaskSource&)> serve_;
  std::mutex mutex_, serving_;
  std::condition_variable ready_;
  bool started_ = false;
  std::vector<std::vector<int>> inbox_;
  std::vector<Result> results_;
  std::vector<std::thread> threads_;
};

}  // namespace fieldguide::testing
