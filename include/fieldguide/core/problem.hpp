// The problem concept and its type-erased value.
//
// A user states a problem as ONE struct (Ceres-style templated functor):
//
//   struct MyProblem {
//     static constexpr int kStates = 2, kControls = 1;   // sizes known at compile time
//     // ... or: int num_states() const;  int num_controls() const;  (runtime sizes)
//     fieldguide::ProblemInfo info() const;               // names, bounds, x0, phases
//     template <class T>
//     void dynamics(int phase, const T& t, std::span<const T> x, std::span<const T> u,
//                   std::span<const T> p, std::span<T> dx) const;
//     // optional members (absent = zero / none):
//     template <class T> T lagrange(int phase, const T& t, std::span<const T> x,
//                                   std::span<const T> u, std::span<const T> p) const;
//     template <class T> T mayer(const T& tf, std::span<const T> xf, std::span<const T> p) const;
//     template <class T> void terminal(const T& tf, std::span<const T> xf,
//                                      std::span<const T> p, std::span<T> psi) const;  // Ψ = 0
//     template <class T> void terminal_inequality(..same.., std::span<T> g) const;     // g ≤ 0
//     template <class T> void path(int phase, const T& t, std::span<const T> x,
//                                  std::span<const T> u, std::span<const T> p,
//                                  std::span<T> c) const;                              // C ≤ 0
//     // interior-point conditions at the end of every phase but the last
//     // (the state is continuous there, so x is both sides' state):
//     template <class T> void junction(int phase, const T& t, std::span<const T> x,
//                                      std::span<const T> p, std::span<T> c) const;   // c = 0
//     template <class T> void junction_inequality(..same..) const;                      // c ≤ 0
//     // the minimum principle's control u*(t, x, λ) = argmin_u H (each player of a
//     // game minimizes or maximizes H as its role says); indirect methods need it:
//     template <class T> void optimal_control(int phase, const T& t, std::span<const T> x,
//                                             std::span<const T> lambda,
//                                             std::span<const T> p, std::span<T> u) const;
//     // initial state from a point of the uncertainty box (when the box is not
//     // simply over the states, e.g. a de-orbit impulse that sets the entry state):
//     std::vector<double> initial_state_from(std::span<const double> sample) const;
//   };
//
// with sizes kParameters, kTerminal, kTerminalInequality, kPath, kJunction,
// kJunctionInequality (or the num_* functions) for the optional parts. `fieldguide::Problem
// p{MyProblem{}};` wraps it; the wrapper instantiates the templates with double and with dual
// numbers, so every later solver gets exact first and second derivatives of
// the very code the user wrote. A member that is there but cannot be called
// that way (see problem_checks.hpp), or a size whose member is missing, is a
// compile error naming the member and the signature it must have.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <type_traits>

#include "fieldguide/core/dual.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/core/problem_checks.hpp"
#include "fieldguide/core/problem_info.hpp"

namespace fieldguide {

template <typename T>
using In = std::span<const T>;
template <typename T>
using Out = std::span<T>;

/// Lengths of the vectors a problem's functions take and return.
struct ProblemSizes {
  int states = 0;
  int controls = 0;
  int parameters = 0;
  int terminal = 0;             ///< equality constraints Ψ = 0 at t_f
  int terminal_inequality = 0;  ///< g ≤ 0 at t_f
  int path = 0;                 ///< C ≤ 0 along the trajectory
  int junction = 0;             ///< c = 0 at the end of each phase but the last
  int junction_inequality = 0;  ///< c ≤ 0 at the end of each phase but the last
};

/// Functions evaluated at one node: argument z = [t, x, u, p].
enum class NodeFunction { Dynamics, Lagrange, Path };
/// Functions evaluated at the end point: argument z = [t_f, x_f, p].
enum class EndpointFunction { Mayer, Terminal, TerminalInequality };

namespace detail {

// Size lookup: `static constexpr int kStates` or `int num_states() const`.
#define FIELDGUIDE_SIZE_TRAIT(fn, constant)      \
  template <typename P>                          \
  int fn(const P& p) {                           \
    if constexpr (requires { P::constant; }) {   \
      return static_cast<int>(P::constant);      \
    } else if constexpr (requires { p.fn(); }) { \
      return static_cast<int>(p.fn());           \
    } else {                                     \
      return 0;                                  \
    }                                            \
  }
FIELDGUIDE_SIZE_TRAIT(num_states, kStates)
FIELDGUIDE_SIZE_TRAIT(num_controls, kControls)
FIELDGUIDE_SIZE_TRAIT(num_parameters, kParameters)
FIELDGUIDE_SIZE_TRAIT(num_terminal, kTerminal)
FIELDGUIDE_SIZE_TRAIT(num_terminal_inequality, kTerminalInequality)
FIELDGUIDE_SIZE_TRAIT(num_path, kPath)
FIELDGUIDE_SIZE_TRAIT(num_junction, kJunction)
FIELDGUIDE_SIZE_TRAIT(num_junction_inequality, kJunctionInequality)
#undef FIELDGUIDE_SIZE_TRAIT

/// The virtual interface for one scalar type.
template <typename T>
class ProblemFunctions {
 public:
  virtual ~ProblemFunctions() = default;
  virtual void dynamics(int phase, const T& t, In<T> x, In<T> u, In<T> p, Out<T> dx) const = 0;
  virtual T lagrange(int phase, const T& t, In<T> x, In<T> u, In<T> p) const = 0;
  virtual T mayer(const T& tf, In<T> xf, In<T> p) const = 0;
  virtual void terminal(const T& tf, In<T> xf, In<T> p, Out<T> psi) const = 0;
  virtual void terminal_inequality(const T& tf, In<T> xf, In<T> p, Out<T> g) const = 0;
  virtual void path(int phase, const T& t, In<T> x, In<T> u, In<T> p, Out<T> c) const = 0;
  virtual void junction(int phase, const T& t, In<T> x, In<T> p, Out<T> c) const = 0;
  virtual void junction_inequality(int phase, const T& t, In<T> x, In<T> p, Out<T> c) const = 0;
  virtual void optimal_control(int phase, const T& t, In<T> x, In<T> lambda, In<T> p,
                               Out<T> u) const = 0;
};

class ProblemConcept : public ProblemFunctions<double>,
                       public ProblemFunctions<Dual1>,
                       public ProblemFunctions<Dual2> {
 public:
  virtual ProblemInfo info() const = 0;
  virtual ProblemSizes sizes() const = 0;
  virtual bool has_lagrange() const = 0;
  virtual bool has_mayer() const = 0;
  virtual bool has_initial_state_map() const = 0;
  virtual bool has_optimal_control() const = 0;
  virtual std::vector<double> initial_state_from(std::span<const double> sample) const = 0;
};

template <typename P>
class ProblemModel final : public ProblemConcept {
 public:
  explicit ProblemModel(P p) : p_(std::move(p)) {}
  ProblemInfo info() const override { return p_.info(); }
  ProblemSizes sizes() const override {
    return {num_states(p_),
            num_controls(p_),
            num_parameters(p_),
            num_terminal(p_),
            num_terminal_inequality(p_),
            num_path(p_),
            num_junction(p_),
            num_junction_inequality(p_)};
  }
  bool has_lagrange() const override { return lagrange_callable<P, double>; }
  bool has_mayer() const override { return mayer_callable<P, double>; }
  bool has_initial_state_map() const override { return initial_state_from_callable<P>; }
  bool has_optimal_control() const override { return optimal_control_callable<P, double>; }
  std::vector<double> initial_state_from(std::span<const double> sample) const override {
    if constexpr (initial_state_from_callable<P>) {
      return p_.initial_state_from(sample);
    } else {
      return {sample.begin(), sample.end()};
    }
  }

#define FIELDGUIDE_FORWARD(T)                                                                    \
  void dynamics(int phase, const T& t, In<T> x, In<T> u, In<T> p, Out<T> dx) const override {    \
    if constexpr (dynamics_callable<P, T>) {                                                     \
      p_.dynamics(phase, t, x, u, p, dx);                                                        \
    }                                                                                            \
  }                                                                                              \
  T lagrange(int phase, const T& t, In<T> x, In<T> u, In<T> p) const override {                  \
    if constexpr (lagrange_callable<P, T>) {                                                     \
      return p_.lagrange(phase, t, x, u, p);                                                     \
    } else {                                                                                     \
      return T(0.0);                                                                             \
    }                                                                                            \
  }                                                                                              \
  T mayer(const T& tf, In<T> xf, In<T> p) const override {                                       \
    if constexpr (mayer_callable<P, T>) {                                                        \
      return p_.mayer(tf, xf, p);                                                                \
    } else {                                                                                     \
      return T(0.0);                                                                             \
    }                                                                                            \
  }                                                                                              \
  void terminal(const T& tf, In<T> xf, In<T> p, Out<T> psi) const override {                     \
    if constexpr (terminal_callable<P, T>) p_.terminal(tf, xf, p, psi);                          \
  }                                                                                              \
  void terminal_inequality(const T& tf, In<T> xf, In<T> p, Out<T> g) const override {            \
    if constexpr (terminal_inequality_callable<P, T>) p_.terminal_inequality(tf, xf, p, g);      \
  }                                                                                              \
  void path(int phase, const T& t, In<T> x, In<T> u, In<T> p, Out<T> c) const override {         \
    if constexpr (path_callable<P, T>) p_.path(phase, t, x, u, p, c);                            \
  }                                                                                              \
  void junction(int phase, const T& t, In<T> x, In<T> p, Out<T> c) const override {              \
    if constexpr (junction_callable<P, T>) p_.junction(phase, t, x, p, c);                       \
  }                                                                                              \
  void junction_inequality(int phase, const T& t, In<T> x, In<T> p, Out<T> c) const override {   \
    if constexpr (junction_inequality_callable<P, T>) p_.junction_inequality(phase, t, x, p, c); \
  }                                                                                              \
  void optimal_control(int phase, const T& t, In<T> x, In<T> lambda, In<T> p, Out<T> u)          \
      const override {                                                                           \
    if constexpr (optimal_control_callable<P, T>) p_.optimal_control(phase, t, x, lambda, p, u); \
  }
  FIELDGUIDE_FORWARD(double)
  FIELDGUIDE_FORWARD(Dual1)
  FIELDGUIDE_FORWARD(Dual2)
#undef FIELDGUIDE_FORWARD

 private:
  P p_;
};

}  // namespace detail

/// What a problem struct must provide to be wrapped: info(). Its other
/// members are checked by detail::check_problem_definition in the constructor
/// rather than here, so that a broken member is a static_assert naming it and
/// its signature, not a constructor that silently does not match.
template <typename P>
concept ProblemDefinition = std::is_copy_constructible_v<P> && requires(const P& p) {
  { p.info() } -> std::convertible_to<ProblemInfo>;
};

/// Type-erased, immutable, cheap-to-copy problem value (pagmo's `problem` is
/// the model). Safe to share between threads as long as the user's functions
/// are pure (they are const members).
class Problem {
 public:
  /// Wraps a user definition; validates the info against the sizes and throws
  /// fieldguide::Error naming the inconsistent field. A member of the wrong
  /// signature, or one that a size asks for but is absent, does not compile.
  // Problem itself is excluded first: checking ProblemDefinition<Problem>
  // would ask whether Problem is copyable while deciding that very question.
  template <typename P>
  requires(!std::is_same_v<std::remove_cvref_t<P>, Problem> &&
           ProblemDefinition<P>) explicit Problem(P definition)
      : impl_(std::make_shared<detail::ProblemModel<P>>(std::move(definition))) {
    detail::check_problem_definition<P>();
    finish();
  }

  /// The definition's info() as validated, with default names filled in
  /// (x1.., u1.. where the definition gave none). Read once at construction.
  const ProblemInfo& info() const { return info_; }
  /// Vector lengths: states, controls, static parameters, constraint counts.
  const ProblemSizes& sizes() const { return sizes_; }
  /// The problem's identifier (info().id), used in files and messages.
  const std::string& id() const { return info_.id; }
  /// True when the definition has a running cost L (J includes ∫ L dt).
  bool has_lagrange() const { return has_lagrange_; }
  /// True when the definition has an end cost Φ(t_f, x_f, p).
  bool has_mayer() const { return has_mayer_; }
  /// True for a parameter optimization without dynamics (no states).
  bool is_static() const { return sizes_.states == 0; }
  /// True when the definition states u*(t, x, λ) (needed by indirect methods).
  bool has_optimal_control() const { return has_optimal_control_; }

  /// Initial state for a point of the uncertainty box info().field.box
  /// (the identity when the box is over the states). Throws Error on a size mismatch.
  std::vector<double> initial_state_from(std::span<const double> sample) const;

  /// A copy with changed data (initial state, bounds, settings); validated like a new problem.
  Problem with_info(ProblemInfo info) const;

  // The user's functions, for T = double and the dual-number types the
  // derivatives use (numerics/derivatives.hpp). Absent optional members give
  // zero (costs) or nothing (constraints, whose outputs() is then 0).

  /// ẋ = f(phase, t, x, u, p) into dx (n_x values).
  template <typename T>
  void dynamics(int phase, const T& t, In<T> x, In<T> u, In<T> p, Out<T> dx) const {
    fns<T>().dynamics(phase, t, x, u, p, dx);
  }
  /// Running cost L(phase, t, x, u, p).
  template <typename T>
  T lagrange(int phase, const T& t, In<T> x, In<T> u, In<T> p) const {
    return fns<T>().lagrange(phase, t, x, u, p);
  }
  /// End cost Φ(t_f, x_f, p).
  template <typename T>
  T mayer(const T& tf, In<T> xf, In<T> p) const {
    return fns<T>().mayer(tf, xf, p);
  }
  /// Terminal equality constraints Ψ(t_f, x_f, p) = 0 into psi.
  template <typename T>
  void terminal(const T& tf, In<T> xf, In<T> p, Out<T> psi) const {
    fns<T>().terminal(tf, xf, p, psi);
  }
  /// Terminal inequality constraints g(t_f, x_f, p) ≤ 0 into g.
  template <typename T>
  void terminal_inequality(const T& tf, In<T> xf, In<T> p, Out<T> g) const {
    fns<T>().terminal_inequality(tf, xf, p, g);
  }
  /// Path constraints C(phase, t, x, u, p) ≤ 0 into c.
  template <typename T>
  void path(int phase, const T& t, In<T> x, In<T> u, In<T> p, Out<T> c) const {
    fns<T>().path(phase, t, x, u, p, c);
  }
  /// Interior-point equalities c(phase, t, x, p) = 0 at the end of `phase`
  /// (0 ≤ phase < number of phases − 1) into c.
  template <typename T>
  void junction(int phase, const T& t, In<T> x, In<T> p, Out<T> c) const {
    fns<T>().junction(phase, t, x, p, c);
  }
  /// Interior-point inequalities c(phase, t, x, p) ≤ 0 at the end of `phase`.
  template <typename T>
  void junction_inequality(int phase, const T& t, In<T> x, In<T> p, Out<T> c) const {
    fns<T>().junction_inequality(phase, t, x, p, c);
  }
  /// Both junction sets at the end of `phase` with z = [t, x, p]: the
  /// equalities, then the inequalities (the form derivatives use).
  template <typename T>
  void evaluate_junction(int phase, In<T> z, Out<T> out) const {
    const int nx = sizes_.states, np = sizes_.parameters;
    const int ne = sizes_.junction, ni = sizes_.junction_inequality;
    In<T> x = z.subspan(1, nx), p = z.subspan(1 + nx, np);
    if (ne) junction(phase, z[0], x, p, out.subspan(0, ne));
    if (ni) junction_inequality(phase, z[0], x, p, out.subspan(ne, ni));
  }

  /// u*(t, x, λ) from the minimum principle; only when has_optimal_control().
  template <typename T>
  void optimal_control(int phase, const T& t, In<T> x, In<T> lambda, In<T> p, Out<T> u) const {
    fns<T>().optimal_control(phase, t, x, lambda, p, u);
  }

  /// Length of z for a node function: 1 + n_x + n_u + n_p.
  int node_arguments() const { return 1 + sizes_.states + sizes_.controls + sizes_.parameters; }
  /// Length of z for an end-point function: 1 + n_x + n_p.
  int endpoint_arguments() const { return 1 + sizes_.states + sizes_.parameters; }
  /// Number of values a node function writes (n_x for the dynamics, 1 for
  /// the running cost, the path-constraint count).
  int outputs(NodeFunction f) const;
  /// Number of values an end-point function writes (1, Ψ's or g's count).
  int outputs(EndpointFunction f) const;

  /// Generic node evaluation with z = [t, x, u, p] (the form derivatives use).
  template <typename T>
  void evaluate(NodeFunction f, int phase, In<T> z, Out<T> out) const {
    const int nx = sizes_.states, nu = sizes_.controls, np = sizes_.parameters;
    const T& t = z[0];
    In<T> x = z.subspan(1, nx), u = z.subspan(1 + nx, nu), p = z.subspan(1 + nx + nu, np);
    switch (f) {
      case NodeFunction::Dynamics: dynamics(phase, t, x, u, p, out); break;
      case NodeFunction::Lagrange: out[0] = lagrange(phase, t, x, u, p); break;
      case NodeFunction::Path: path(phase, t, x, u, p, out); break;
    }
  }
  /// Generic end-point evaluation with z = [t_f, x_f, p].
  template <typename T>
  void evaluate(EndpointFunction f, In<T> z, Out<T> out) const {
    const int nx = sizes_.states, np = sizes_.parameters;
    const T& tf = z[0];
    In<T> xf = z.subspan(1, nx), p = z.subspan(1 + nx, np);
    switch (f) {
      case EndpointFunction::Mayer: out[0] = mayer(tf, xf, p); break;
      case EndpointFunction::Terminal: terminal(tf, xf, p, out); break;
      case EndpointFunction::TerminalInequality: terminal_inequality(tf, xf, p, out); break;
    }
  }

 private:
  template <typename T>
  const detail::ProblemFunctions<T>& fns() const {
    return static_cast<const detail::ProblemFunctions<T>&>(*impl_);
  }
  void finish();  // reads info and sizes once, validates, fills default names

  std::shared_ptr<const detail::ProblemConcept> impl_;
  ProblemInfo info_;
  ProblemSizes sizes_;
  bool has_lagrange_ = false;
  bool has_mayer_ = false;
  bool has_optimal_control_ = false;
};

/// Throws Error if info is inconsistent with sizes (the message names the field).
void validate(const ProblemInfo& info, const ProblemSizes& sizes);

}  // namespace fieldguide
