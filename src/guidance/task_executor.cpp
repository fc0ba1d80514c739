#include "task_executor.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>

#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/remote_workers.hpp"

namespace fieldguide::detail {
namespace {

void run_on_threads(const std::vector<int>& tasks, int workers,
                    const std::function<std::string(int)>& work,
                    const std::function<void(int, const std::string&)>& done) {
  std::mutex mutex;  // one done() at a time, and the first failure
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  {
    std::vector<std::jthread> pool;
    for (int w = 0; w < workers; ++w)
      pool.emplace_back([&] {
        try {
          for (std::size_t k; (k = next++) < tasks.size();) {
            const std::string payload = work(tasks[k]);
            const std::lock_guard<std::mutex> lock(mutex);
            done(tasks[k], payload);
          }
        } catch (...) {
          const std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
          next = tasks.size();  // the others stop after their current task
        }
      });
  }
  if (failure) std::rethrow_exception(failure);
}

// In a forked child: each of its tasks' "TASK\tPAYLOAD" lines, or "!WHAT" on
// an exception; never returns.
[[noreturn]] void child(const std::vector<int>& tasks, int first, int stride, int fd,
                        const std::function<std::string(int)>& work) {
  auto write_all = [fd](const std::string& line) {
    for (std::size_t off = 0; off < line.size();) {
      const ssize_t m = ::write(fd, line.data() + off, line.size() - off);
      if (m <= 0) ::_exit(3);
      off += static_cast<std::size_t>(m);
    }
  };
  int code = 0;
  try {
    for (std::size_t k = first; k < tasks.size(); k += stride)
      write_all(std::to_string(tasks[k]) + "\t" + work(tasks[k]) + "\n");
  } catch (const std::exception& e) {
    write_all(std::string("!") + e.what() + "\n");
    code = 2;
  }
  ::close(fd);
  ::_exit(code);  // no destructors or atexit handlers of the parent's state
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string buffer;
};

// Hands every complete line in w's buffer to done (or records an error).
void drain_lines(Worker& w, const std::function<void(int, const std::string&)>& done,
                 std::string& error) {
  for (std::size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;) {
    const std::string line = w.buffer.substr(0, nl);
    w.buffer.erase(0, nl + 1);
    if (!error.empty()) continue;
    if (!line.empty() && line[0] == '!') {
      error = "worker: " + line.substr(1);
      continue;
    }
    const std::size_t tab = line.find('\t');
    try {
      if (tab == std::string::npos) throw Error("worker: a result line without its task");
      done(std::stoi(line.substr(0, tab)), line.substr(tab + 1));
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
}

// Reads every worker's pipe until all are closed.
void collect(std::vector<Worker>& pool, const std::function<void(int, const std::string&)>& done,
             std::string& error) {
  std::vector<pollfd> polls;
  for (;;) {
    polls.clear();
    for (const Worker& w : pool)
      if (w.fd >= 0) polls.push_back({w.fd, POLLIN, 0});
    if (polls.empty()) return;
    if (::poll(polls.data(), polls.size(), -1) < 0) {
      if (errno == EINTR) continue;
      error = "waiting for the worker processes failed";
      return;
    }
    for (Worker& w : pool) {
      if (w.fd < 0) continue;
      const auto it =
          std::find_if(polls.begin(), polls.end(), [&](const pollfd& p) { return p.fd == w.fd; });
      if (it == polls.end() || !(it->revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char chunk[65536];
      const ssize_t m = ::read(w.fd, chunk, sizeof chunk);
      if (m < 0 && errno == EINTR) continue;
      if (m <= 0) {
        ::close(w.fd);
        w.fd = -1;
        continue;
      }
      w.buffer.append(chunk, static_cast<std::size_t>(m));
      drain_lines(w, done, error);
    }
  }
}

// Waits for every worker; the first abnormal end becomes `error` if none yet.
void reap(std::vector<Worker>& pool, std::string& error) {
  for (Worker& w : pool) {
    if (w.fd >= 0) ::close(w.fd);
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!error.empty() || (WIFEXITED(status) && WEXITSTATUS(status) == 0)) continue;
    error = WIFSIGNALED(status)
                ? "a worker process was killed by signal " + std::to_string(WTERMSIG(status)) +
                      " (" + ::strsignal(WTERMSIG(status)) + ")"
                : "a worker process ended with exit code " + std::to_string(WEXITSTATUS(status));
  }
}

void run_in_processes(const std::vector<int>& tasks, int workers,
                      const std::function<std::string(int)>& work,
                      const std::function<void(int, const std::string&)>& done) {
  std::fflush(nullptr);  // no buffered output is written twice
  std::vector<Worker> pool(workers);
  for (int w = 0; w < workers; ++w) {
    int fds[2];
    if (::pipe(fds) != 0) throw Error("cannot create a pipe for a worker process");
    const pid_t pid = ::fork();
    if (pid < 0) throw Error("cannot start a worker process", "run with one thread");
    if (pid == 0) {
      ::close(fds[0]);
      child(tasks, w, workers, fds[1], work);
    }
    ::close(fds[1]);
    pool[w] = {pid, fds[0], {}};
  }
  std::string error;
  collect(pool, done, error);
  reap(pool, error);
  if (!error.empty()) throw Error(error, "run with one thread to see the failure");
}

}  // namespace

void run_tasks(const std::vector<int>& tasks, int workers, Executor executor,
               const std::function<std::string(int)>& work,
               const std::function<void(int, const std::string&)>& done) {
  workers = std::max(1, std::min<int>(workers, static_cast<int>(tasks.size())));
  if (executor == Executor::Serial || workers == 1) {
    for (int task : tasks) done(task, work(task));
    return;
  }
  if (executor == Executor::Threads)
    run_on_threads(tasks, workers, work, done);
  else
    run_in_processes(tasks, workers, work, done);
}

void run_remote(const std::vector<int>& tasks, RemoteWorkers& workers,
                const std::function<void(int, const std::string&)>& done) {
  const int n = workers.size();
  std::size_t next = 0;
  int busy = 0;
  for (int w = 0; w < n; ++w) {
    if (next < tasks.size()) {
      workers.assign(w, tasks[next++]);
      ++busy;
    } else {
      workers.release(w);
    }
  }
  while (busy > 0) {
    const RemoteWorkers::Result r = workers.receive();
    --busy;
    if (next < tasks.size()) {
      workers.assign(r.worker, tasks[next++]);
      ++busy;
    } else {
      workers.release(r.worker);
    }
    done(r.task, r.payload);
  }
}

}  // namespace fieldguide::detail
