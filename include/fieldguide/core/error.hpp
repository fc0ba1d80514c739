// Errors that reach the user. Numerical outcomes (a failed integration, an
// NLP that did not converge) are statuses, not exceptions; an Error means the
// request itself cannot be carried out (bad input, unreadable file, ...).
#pragma once

#include <stdexcept>
#include <string>

namespace fieldguide {

/// A request that cannot be carried out. what() is one line saying what is
/// wrong (and where: file, line, key); hint() says what to try, may be empty.
class Error : public std::runtime_error {
 public:
  /// `what`: the one-line message; `hint`: what to try (shown as "hint: ...").
  explicit Error(const std::string& what, std::string hint = {})
      : std::runtime_error(what), hint_(std::move(hint)) {}
  const std::string& hint() const noexcept { return hint_; }  ///< may be empty

 private:
  std::string hint_;
};

}  // namespace fieldguide
