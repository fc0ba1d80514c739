// Small problems with known answers, shared by the solver tests.
#pragma once

#include <span>

#include "fieldguide/core/problem.hpp"

namespace fieldguide::testing {

// min ∫ u²/2 dt, x' = u, x(0) = 0, x(1) = 1: u = 1, J = 1/2, costate λ ≡ −1
// (so ν = −1); optimal_control from the minimum principle, u = −λ.
struct MinimumEnergy {
  static constexpr int kStates = 1, kControls = 1, kTerminal = 1;
  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "minimum-energy";
    i.phases = {{"one", fieldguide::Interval::fixed(1.0), {{-10, 10}}, {}}};
    i.initial_state = {0.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - 1.0;
  }
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    u[0] = -lam[0];
  }
};

}  // namespace fieldguide::testing
