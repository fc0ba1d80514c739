// Constraints and costs added to the Gauss transcription beyond what the
// problem states, the way Drake lets a user add constraints to a trajectory
// optimization's program: a function of one node's [t, x, u, p] held between
// bounds at every collocation node of the chosen phases, a function of the end
// point [t_f, x_f, p] held between bounds, and a cost of the end point added
// to J.
//
// Each term is ONE callable written over the scalar type, as the problem's
// own members are; it is instantiated here with double and the dual numbers
// of core/dual.hpp, so the NLP gets exact first and second derivatives of it.
// A callable that cannot be called that way is a compile error saying how it
// must look.
//
//   auto keep_out = node_constraint(
//       "below the ceiling",
//       []<typename T>(std::span<const T> z, std::span<T> out) { out[0] = z[1]; },  // x1
//       {-kInf}, {1.0 / 9.0});
//   CollocationOptions options;
//   options.additions.node_constraints.push_back(keep_out);
//
// Node terms hold at the Legendre–Gauss nodes only, like the problem's path
// constraints (between nodes the polynomial may go past a bound by the
// discretization error that mesh refinement controls).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "fieldguide/core/dual.hpp"

namespace fieldguide {

class Problem;

/// True when F can be called as f(std::span<const S> z, std::span<S> out)
/// for S = double and the two dual-number types the derivatives use.
template <typename F>
inline constexpr bool is_generic_vector_function_v = std::is_copy_constructible_v<F>&&
    std::is_invocable_v<const F&, std::span<const double>, std::span<double>>&&
        std::is_invocable_v<const F&, std::span<const Dual1>, std::span<Dual1>>&&
            std::is_invocable_v<const F&, std::span<const Dual2>, std::span<Dual2>>;

/// A vector function out = f(z) kept for every scalar type the transcription
/// evaluates it with. Copying copies the callable. Solves on several threads
/// (a field's extremals) call their own copies at once, so a callable must
/// not reach shared mutable state through a capture.
class GenericFunction {
 public:
  GenericFunction() = default;
  /// `outputs`: the length of `out`. F is a template lambda
  /// `[]<typename T>(std::span<const T> z, std::span<T> out) {...}` or a
  /// struct with a templated operator() of that form.
  template <typename F>
  GenericFunction(F f, int outputs) : outputs_(outputs) {
    static_assert(is_generic_vector_function_v<F>,
                  "a transcription term must be a copyable callable "
                  "f(std::span<const T> z, std::span<T> out) for every scalar T "
                  "(write it as []<typename T>(std::span<const T> z, std::span<T> out) {...})");
    if constexpr (is_generic_vector_function_v<F>) {  // only the message above on misuse
      f0_ = f;
      f1_ = f;
      f2_ = std::move(f);
    }
  }
  int outputs() const { return outputs_; }
  bool empty() const { return !f0_; }
  template <typename S>
  void operator()(std::span<const S> z, std::span<S> out) const {
    if constexpr (std::is_same_v<S, double>) {
      f0_(z, out);
    } else if constexpr (std::is_same_v<S, Dual1>) {
      f1_(z, out);
    } else {
      static_assert(std::is_same_v<S, Dual2>, "GenericFunction: double, Dual1 or Dual2 only");
      f2_(z, out);
    }
  }

 private:
  int outputs_ = 0;
  std::function<void(std::span<const double>, std::span<double>)> f0_;
  std::function<void(std::span<const Dual1>, std::span<Dual1>)> f1_;
  std::function<void(std::span<const Dual2>, std::span<Dual2>)> f2_;
};

/// lower ≤ c(t, x, u, p) ≤ upper at every collocation node of `phases`.
struct NodeConstraint {
  std::string name;          ///< in messages and reports
  GenericFunction function;  ///< of z = [t, x (n_x), u (n_u), p (n_p)]
  /// One bound per output of the function; equal for an equality, ±kInf
  /// (or ±1e19) for none.
  std::vector<double> lower, upper;
  std::vector<int> phases;  ///< the phases it holds in (0-based); empty: every phase
};

/// lower ≤ e(t_f, x_f, p) ≤ upper at the end of the last phase.
struct EndpointConstraint {
  std::string name;
  GenericFunction function;  ///< of z = [t_f, x_f (n_x), p (n_p)]
  std::vector<double> lower, upper;
};

/// A cost Φ_add(t_f, x_f, p) added to the problem's J.
struct EndpointCost {
  std::string name;
  GenericFunction function;  ///< one output, of z = [t_f, x_f (n_x), p (n_p)]
};

template <typename F>
NodeConstraint node_constraint(std::string name, F f, std::vector<double> lower,
                               std::vector<double> upper, std::vector<int> phases = {}) {
  const int outputs = static_cast<int>(lower.size());
  return {std::move(name), GenericFunction(std::move(f), outputs), std::move(lower),
          std::move(upper), std::move(phases)};
}

template <typename F>
EndpointConstraint endpoint_constraint(std::string name, F f, std::vector<double> lower,
                                       std::vector<double> upper) {
  const int outputs = static_cast<int>(lower.size());
  return {std::move(name), GenericFunction(std::move(f), outputs), std::move(lower),
          std::move(upper)};
}

template <typename F>
EndpointCost endpoint_cost(std::string name, F f) {
  return {std::move(name), GenericFunction(std::move(f), 1)};
}

/// Everything added to a transcription; CollocationOptions::additions applies
/// it to every mesh a solve builds (so refinement keeps it).
struct TranscriptionAdditions {
  std::vector<NodeConstraint> node_constraints;
  std::vector<EndpointConstraint> endpoint_constraints;
  std::vector<EndpointCost> endpoint_costs;
  bool empty() const {
    return node_constraints.empty() && endpoint_constraints.empty() && endpoint_costs.empty();
  }
  /// Throws Error naming the term: no function, no outputs, bounds of the
  /// wrong length or crossed (lower > upper, NaN), a phase out of range.
  void validate(const Problem& problem) const;
};

}  // namespace fieldguide
