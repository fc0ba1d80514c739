// A junction condition whose signature does not match (the controls passed
// too): it would never be called, and the condition would be silently absent.
#include <span>

#include "fieldguide/core/problem.hpp"

struct JunctionWrongSignature {
  static constexpr int kStates = 1, kControls = 1, kJunction = 1;
  fieldguide::ProblemInfo info() const { return {}; }
  template <class T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[0];
  }
  template <class T>
  void junction(int, const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                std::span<T> c) const {
    c[0] = x[0] - 1.0;
  }
};

int main() {
  const fieldguide::Problem problem{JunctionWrongSignature{}};
}
