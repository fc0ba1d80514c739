// Compile-time checks of a user's problem struct (issue #19, item 6).
//
// The wrapper (problem.hpp) calls each optional member only if that call is
// well-formed, so that absent members can mean zero or none. Without these
// checks the same test also hid broken members: a `dynamics` that is not a
// template, or a `terminal` taking std::span<T> where std::span<const T> is
// passed, compiled, and its derivatives were zero or its constraint absent.
//
// So every member is looked at in three steps, each with its own message:
//   1. a size that says the member is needed (kTerminal > 0, ...) but no
//      member of that name, or a member whose size is never declared;
//   2. a member of that name that cannot be called for T = double with the
//      library's arguments (wrong spans, argument count, return type, const);
//   3. a member callable for double but not for the dual numbers Dual1 and
//      Dual2 that give exact first and second derivatives (not a template).
// check_problem_definition<P>() holds the static_asserts; the Problem
// constructor calls it. The *_callable concepts are also what the wrapper
// uses to decide whether to call a member, so the two cannot disagree.
#pragma once

#include <concepts>
#include <span>
#include <type_traits>
#include <vector>

#include "fieldguide/core/dual.hpp"

namespace fieldguide::detail {

// ------------------------------------------------------------ declared sizes

// A size asks for its member when its constant is positive, or when the
// problem has the num_* function: that value is known only at run time, so
// the member must exist. The constant wins over the function, as in
// problem.hpp's size lookup. A constant that is not a constant expression is
// likewise taken as a run-time size.
#define FIELDGUIDE_DECLARES(fn, constant)                                                 \
  template <typename P>                                                                   \
  consteval bool declares_##fn() {                                                        \
    if constexpr (requires { typename std::integral_constant<int, int(P::constant)>; }) { \
      return int(P::constant) > 0;                                                        \
    } else if constexpr (requires { P::constant; }) {                                     \
      return true;                                                                        \
    } else {                                                                              \
      return requires(const P& p) {                                                       \
        p.fn();                                                                           \
      };                                                                                  \
    }                                                                                     \
  }
FIELDGUIDE_DECLARES(num_states, kStates)
FIELDGUIDE_DECLARES(num_terminal, kTerminal)
FIELDGUIDE_DECLARES(num_terminal_inequality, kTerminalInequality)
FIELDGUIDE_DECLARES(num_path, kPath)
FIELDGUIDE_DECLARES(num_junction, kJunction)
FIELDGUIDE_DECLARES(num_junction_inequality, kJunctionInequality)
#undef FIELDGUIDE_DECLARES

// Whether the struct says how many outputs a member has at all: the constant
// (zero included: "none, on purpose") or the run-time num_* function. A
// member without either would never be called (its size defaults to zero).
#define FIELDGUIDE_SIZED(fn, constant) \
  template <typename P>                \
  consteval bool sizes_##fn() {        \
    return requires {                  \
      P::constant;                     \
    }                                  \
    || requires(const P& p) {          \
      p.fn();                          \
    };                                 \
  }
FIELDGUIDE_SIZED(num_states, kStates)
FIELDGUIDE_SIZED(num_terminal, kTerminal)
FIELDGUIDE_SIZED(num_terminal_inequality, kTerminalInequality)
FIELDGUIDE_SIZED(num_path, kPath)
FIELDGUIDE_SIZED(num_junction, kJunction)
FIELDGUIDE_SIZED(num_junction_inequality, kJunctionInequality)
#undef FIELDGUIDE_SIZED

// ------------------------------------------------------------ named members

// Whether the struct has a member of this name at all, whatever its
// signature: `&P::f` names a non-template, non-overloaded member and
// `&P::template f<double>` a member template. A member that is neither but
// can still be called (an overload set) counts too, through *_callable below.
#define FIELDGUIDE_NAMES(member)      \
  template <typename P>               \
  concept names_##member = requires { \
    &P::member;                       \
  }                                   \
  || requires {                       \
    &P::template member<double>;      \
  };
FIELDGUIDE_NAMES(dynamics)
FIELDGUIDE_NAMES(lagrange)
FIELDGUIDE_NAMES(mayer)
FIELDGUIDE_NAMES(terminal)
FIELDGUIDE_NAMES(terminal_inequality)
FIELDGUIDE_NAMES(path)
FIELDGUIDE_NAMES(junction)
FIELDGUIDE_NAMES(junction_inequality)
FIELDGUIDE_NAMES(optimal_control)
FIELDGUIDE_NAMES(initial_state_from)
#undef FIELDGUIDE_NAMES

// ------------------------------------------------------------ callable members

// Exactly the calls the wrapper makes, on a const struct, for scalar S.
// A cost must return S itself: a double returned for a dual S would convert
// silently and drop the derivatives.
template <typename R, typename S>
concept returns_scalar = std::same_as<std::remove_cvref_t<R>, S>;

template <typename P, typename S>
concept dynamics_callable = requires(const P& p, int phase, const S& t, std::span<const S> in,
                                     std::span<S> out) {
  { p.dynamics(phase, t, in, in, in, out) } -> std::same_as<void>;
};
template <typename P, typename S>
concept lagrange_callable = requires(const P& p, int phase, const S& t, std::span<const S> in) {
  { p.lagrange(phase, t, in, in, in) } -> returns_scalar<S>;
};
template <typename P, typename S>
concept mayer_callable = requires(const P& p, const S& tf, std::span<const S> in) {
  { p.mayer(tf, in, in) } -> returns_scalar<S>;
};
template <typename P, typename S>
concept terminal_callable = requires(const P& p, const S& tf, std::span<const S> in,
                                     std::span<S> out) {
  { p.terminal(tf, in, in, out) } -> std::same_as<void>;
};
template <typename P, typename S>
concept terminal_inequality_callable = requires(const P& p, const S& tf, std::span<const S> in,
                                                std::span<S> out) {
  { p.terminal_inequality(tf, in, in, out) } -> std::same_as<void>;
};
template <typename P, typename S>
concept path_callable = requires(const P& p, int phase, const S& t, std::span<const S> in,
                                 std::span<S> out) {
  { p.path(phase, t, in, in, in, out) } -> std::same_as<void>;
};
template <typename P, typename S>
concept junction_callable = requires(const P& p, int phase, const S& t, std::span<const S> in,
                                     std::span<S> out) {
  { p.junction(phase, t, in, in, out) } -> std::same_as<void>;
};
template <typename P, typename S>
concept junction_inequality_callable = requires(const P& p, int phase, const S& t,
                                                std::span<const S> in, std::span<S> out) {
  { p.junction_inequality(phase, t, in, in, out) } -> std::same_as<void>;
};
template <typename P, typename S>
concept optimal_control_callable = requires(const P& p, int phase, const S& t,
                                            std::span<const S> in, std::span<S> out) {
  { p.optimal_control(phase, t, in, in, in, out) } -> std::same_as<void>;
};
// Called with doubles only (it maps a sample of the uncertainty box).
template <typename P>
concept initial_state_from_callable = requires(const P& p, std::span<const double> sample) {
  { p.initial_state_from(sample) } -> std::convertible_to<std::vector<double>>;
};

// ------------------------------------------------------------ the checks

// The signatures the messages show.
#define FIELDGUIDE_SIG_DYNAMICS                                                    \
  "template <class T> void dynamics(int phase, const T& t, std::span<const T> x, " \
  "std::span<const T> u, std::span<const T> p, std::span<T> dx) const"
#define FIELDGUIDE_SIG_LAGRANGE                                                 \
  "template <class T> T lagrange(int phase, const T& t, std::span<const T> x, " \
  "std::span<const T> u, std::span<const T> p) const"
#define FIELDGUIDE_SIG_MAYER \
  "template <class T> T mayer(const T& tf, std::span<const T> xf, std::span<const T> p) const"
#define FIELDGUIDE_SIG_TERMINAL                                                                 \
  "template <class T> void terminal(const T& tf, std::span<const T> xf, std::span<const T> p, " \
  "std::span<T> psi) const"
#define FIELDGUIDE_SIG_TERMINAL_INEQUALITY                                           \
  "template <class T> void terminal_inequality(const T& tf, std::span<const T> xf, " \
  "std::span<const T> p, std::span<T> g) const"
#define FIELDGUIDE_SIG_PATH                                                    \
  "template <class T> void path(int phase, const T& t, std::span<const T> x, " \
  "std::span<const T> u, std::span<const T> p, std::span<T> c) const"
#define FIELDGUIDE_SIG_JUNCTION                                                    \
  "template <class T> void junction(int phase, const T& t, std::span<const T> x, " \
  "std::span<const T> p, std::span<T> c) const"
#define FIELDGUIDE_SIG_JUNCTION_INEQUALITY                                                    \
  "template <class T> void junction_inequality(int phase, const T& t, std::span<const T> x, " \
  "std::span<const T> p, std::span<T> c) const"
#define FIELDGUIDE_SIG_OPTIMAL_CONTROL                                                    \
  "template <class T> void optimal_control(int phase, const T& t, std::span<const T> x, " \
  "std::span<const T> lambda, std::span<const T> p, std::span<T> u) const"

// Steps 2 and 3 for one member; a present member gets at most one message.
// Step 3 also catches an overload set for double that step 2 cannot name.
#define FIELDGUIDE_CHECK_MEMBER(member, signature)                                        \
  static_assert(!names_##member<P> || member##_callable<P, double>,                       \
                "fieldguide::Problem: `" #member "` must be `" signature "`");            \
  static_assert(!member##_callable<P, double> ||                                          \
                    (member##_callable<P, Dual1> && member##_callable<P, Dual2>),         \
                "fieldguide::Problem: `" #member "` must be `" signature                  \
                "` for T = double and for the dual numbers fieldguide::Dual1 and "        \
                "fieldguide::Dual2 that give its exact derivatives; it works for double " \
                "only (not a template on T, or a double where T belongs)");

// Step 1 for a member that a declared size asks for.
#define FIELDGUIDE_CHECK_REQUIRED(member, signature, fn, constant)                               \
  static_assert(!declares_##fn<P>() || names_##member<P> || member##_callable<P, double>,        \
                "fieldguide::Problem: `" #member "` is missing: the problem declares " #constant \
                " > 0 (or " #fn "()) but has no member `" #member "`; add `" signature "`");

// The converse of step 1: a member whose size is never declared. It would
// be silently unused: a terminal constraint without kTerminal is no constraint.
#define FIELDGUIDE_CHECK_SIZED(member, fn, constant)                                     \
  static_assert(!(names_##member<P> || member##_callable<P, double>) || sizes_##fn<P>(), \
                "fieldguide::Problem: `" #member                                         \
                "` is defined but the problem declares no " #constant " (or " #fn        \
                "()), so it would never be called; add `static constexpr "               \
                "int " #constant " = N;` with N its number of outputs");

/// Fails to compile, naming the member and its expected signature, when P
/// lacks a member its sizes ask for or has one the library cannot call.
template <typename P>
constexpr void check_problem_definition() {
  FIELDGUIDE_CHECK_REQUIRED(dynamics, FIELDGUIDE_SIG_DYNAMICS, num_states, kStates)
  FIELDGUIDE_CHECK_REQUIRED(terminal, FIELDGUIDE_SIG_TERMINAL, num_terminal, kTerminal)
  FIELDGUIDE_CHECK_REQUIRED(terminal_inequality, FIELDGUIDE_SIG_TERMINAL_INEQUALITY,
                            num_terminal_inequality, kTerminalInequality)
  FIELDGUIDE_CHECK_REQUIRED(path, FIELDGUIDE_SIG_PATH, num_path, kPath)
  FIELDGUIDE_CHECK_REQUIRED(junction, FIELDGUIDE_SIG_JUNCTION, num_junction, kJunction)
  FIELDGUIDE_CHECK_REQUIRED(junction_inequality, FIELDGUIDE_SIG_JUNCTION_INEQUALITY,
                            num_junction_inequality, kJunctionInequality)
  FIELDGUIDE_CHECK_SIZED(dynamics, num_states, kStates)
  FIELDGUIDE_CHECK_SIZED(terminal, num_terminal, kTerminal)
  FIELDGUIDE_CHECK_SIZED(terminal_inequality, num_terminal_inequality, kTerminalInequality)
  FIELDGUIDE_CHECK_SIZED(path, num_path, kPath)
  FIELDGUIDE_CHECK_SIZED(junction, num_junction, kJunction)
  FIELDGUIDE_CHECK_SIZED(junction_inequality, num_junction_inequality, kJunctionInequality)
  FIELDGUIDE_CHECK_MEMBER(dynamics, FIELDGUIDE_SIG_DYNAMICS)
  FIELDGUIDE_CHECK_MEMBER(lagrange, FIELDGUIDE_SIG_LAGRANGE)
  FIELDGUIDE_CHECK_MEMBER(mayer, FIELDGUIDE_SIG_MAYER)
  FIELDGUIDE_CHECK_MEMBER(terminal, FIELDGUIDE_SIG_TERMINAL)
  FIELDGUIDE_CHECK_MEMBER(terminal_inequality, FIELDGUIDE_SIG_TERMINAL_INEQUALITY)
  FIELDGUIDE_CHECK_MEMBER(path, FIELDGUIDE_SIG_PATH)
  FIELDGUIDE_CHECK_MEMBER(junction, FIELDGUIDE_SIG_JUNCTION)
  FIELDGUIDE_CHECK_MEMBER(junction_inequality, FIELDGUIDE_SIG_JUNCTION_INEQUALITY)
  FIELDGUIDE_CHECK_MEMBER(optimal_control, FIELDGUIDE_SIG_OPTIMAL_CONTROL)
  static_assert(!names_initial_state_from<P> || initial_state_from_callable<P>,
                "fieldguide::Problem: `initial_state_from` must be `std::vector<double> "
                "initial_state_from(std::span<const double> sample) const`");
}

#undef FIELDGUIDE_CHECK_REQUIRED
#undef FIELDGUIDE_CHECK_SIZED
#undef FIELDGUIDE_CHECK_MEMBER
#undef FIELDGUIDE_SIG_DYNAMICS
#undef FIELDGUIDE_SIG_LAGRANGE
#undef FIELDGUIDE_SIG_MAYER
#undef FIELDGUIDE_SIG_TERMINAL
#undef FIELDGUIDE_SIG_TERMINAL_INEQUALITY
#undef FIELDGUIDE_SIG_PATH
#undef FIELDGUIDE_SIG_JUNCTION
#undef FIELDGUIDE_SIG_JUNCTION_INEQUALITY
#undef FIELDGUIDE_SIG_OPTIMAL_CONTROL

}  // namespace fieldguide::detail
