// Ctrl-C during a long call. The library's stop hooks (NlpOptions::
// stop_requested, the swarm's and the root finder's per-iteration callbacks,
// the field's progress) poll an Interruption, which takes the GIL for a moment
// so that Python runs its signal handlers. Once tripped it stays tripped, so
// every later stage of the call (the next mesh, the next swarm) stops at
// once; after the call, raise_if_tripped() turns it into KeyboardInterrupt
// whose message names the call, and nothing of the stopped call is returned.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "bindings.hpp"

namespace fieldguide::python {

/// Thrown through the library from a callback hook to end a call early.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted by Ctrl-C") {}
};

class Interruption {
 public:
  /// `call`: the Python function's name, for the KeyboardInterrupt's message.
  explicit Interruption(std::string call)
      : call_(std::move(call)), tripped_(std::make_shared<std::atomic<bool>>(false)) {}

  /// True once a signal handler raised (KeyboardInterrupt, by default for
  /// SIGINT). Callable from any thread without the GIL; Python delivers
  /// signals only to its main thread, so only a call made there can trip.
  bool poll() const;
  /// For NlpOptions::stop_requested.
  std::function<bool()> nlp_hook() const {
    return [self = *this] { return self.poll(); };
  }
  /// For a per-iteration callback (PsoOptions::on_iteration,
  /// RootOptions::on_iteration): throws Interrupted once tripped.
  std::function<void(int, double)> iteration_hook() const {
    return [self = *this](int, double) {
      if (self.poll()) throw Interrupted();
    };
  }
  /// With the GIL: raises KeyboardInterrupt if tripped.
  void raise_if_tripped() const;

 private:
  std::string call_;
  std::shared_ptr<std::atomic<bool>> tripped_;
};

/// Runs `work` without the GIL under `stop`: KeyboardInterrupt when it was
/// interrupted (whether the library then threw or returned a stopped
/// answer), otherwise its result or its own exception.
template <typename Work>
auto run_interruptibly(const Interruption& stop, Work&& work) {
  std::optional<decltype(work())> result;
  try {
    py::gil_scoped_release released;
    result.emplace(work());
  } catch (...) {
    stop.raise_if_tripped();
    throw;
  }
  stop.raise_if_tripped();
  return std::move(*result);
}

}  // namespace fieldguide::python
