// Forward-mode dual numbers: the scalar type that turns one templated user
// functor into exact first derivatives (Dual<double, N>) and, nested, second
// derivatives (Dual<Dual<double, N>, N>).
//
// It lives in core rather than numerics because the type-erased Problem must
// instantiate the user's templates with it at the moment the problem is
// wrapped, and lower layers may not include higher ones.
//
// User code writes `using namespace fieldguide::math;` (or `using std::sin;`
// etc.) and calls sin(x), sqrt(x), pow(x, a) unqualified, exactly as with
// Ceres' Jet: the double overloads come from std, the dual ones by ADL.
#pragma once

#include <array>
#include <cmath>
#include <ostream>
#include <type_traits>

namespace fieldguide {

template <typename T, int N>
struct Dual;

template <typename T>
struct is_dual : std::false_type {};
template <typename T, int N>
struct is_dual<Dual<T, N>> : std::true_type {};
template <typename T>
inline constexpr bool is_dual_v = is_dual<T>::value;

/// Value of any scalar, dual or plain: the double at the bottom of the nesting.
template <typename T>
constexpr double value_of(const T& x) {
  if constexpr (is_dual_v<T>) {
    return value_of(x.v);
  } else {
    return static_cast<double>(x);
  }
}

/// A value v and N directional derivatives d. T is double or another Dual.
template <typename T, int N>
struct Dual {
  T v{};
  std::array<T, N> d{};

  constexpr Dual() = default;
  // Implicit from constants so that user code may write `T x = 2.0;`.
  template <typename S>
  requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) constexpr Dual(const S& value)
      : v(value) {}  // NOLINT(google-explicit-constructor)
  /// A variable: value plus unit derivative in direction i.
  static constexpr Dual variable(const T& value, int i) {
    Dual r(value);
    r.d[i] = T(1.0);
    return r;
  }

  constexpr Dual& operator+=(const Dual& b) {
    v += b.v;
    for (int i = 0; i < N; ++i) d[i] += b.d[i];
    return *this;
  }
  constexpr Dual& operator-=(const Dual& b) {
    v -= b.v;
    for (int i = 0; i < N; ++i) d[i] -= b.d[i];
    return *this;
  }
  constexpr Dual& operator*=(const Dual& b) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * b.v + v * b.d[i];
    v *= b.v;
    return *this;
  }
  constexpr Dual& operator/=(const Dual& b) {
    const T inv = T(1.0) / b.v;
    v *= inv;
    for (int i = 0; i < N; ++i) d[i] = (d[i] - v * b.d[i]) * inv;
    return *this;
  }
};

// A scalar that may be combined with Dual<T, N>: an arithmetic constant or T.
template <typename S, typename T>
concept DualOperand = std::is_arithmetic_v<S> || std::is_same_v<S, T>;

/// Builds a result from value f and derivative factor df: d(result) = df * d(x).
template <typename T, int N>
constexpr Dual<T, N> chain(const Dual<T, N>& x, const T& f, const T& df) {
  Dual<T, N> r(f);
  for (int i = 0; i < N; ++i) r.d[i] = df * x.d[i];
  return r;
}

// ------------------------------------------------------------------ arithmetic
template <typename T, int N>
constexpr Dual<T, N> operator+(const Dual<T, N>& a) {
  return a;
}
template <typename T, int N>
constexpr Dual<T, N> operator-(const Dual<T, N>& a) {
  Dual<T, N> r(-a.v);
  for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
  return r;
}
template <typename T, int N>
constexpr Dual<T, N> operator+(Dual<T, N> a, const Dual<T, N>& b) {
  return a += b;
}
template <typename T, int N>
constexpr Dual<T, N> operator-(Dual<T, N> a, const Dual<T, N>& b) {
  return a -= b;
}
template <typename T, int N>
constexpr Dual<T, N> operator*(Dual<T, N> a, const Dual<T, N>& b) {
  return a *= b;
}
template <typename T, int N>
constexpr Dual<T, N> operator/(Dual<T, N> a, const Dual<T, N>& b) {
  return a /= b;
}

template <typename T, int N, DualOperand<T> S>
constexpr Dual<T, N> operator+(Dual<T, N> a, const S& b) {
  a.v += b;
  return a;
}
template <typename T, int N, DualOperand<T> S>
constexpr Dual<T, N> operator+(const S& b, Dual<T, N> a) {
  a.v += b;
  return a;
}
template <typename T, int N, DualOperand<T> S>
constexpr Dual<T, N> operator-(Dual<T, N> a, const S& b) {
  a.v -= b;
  return a;
}
template <typename T, int N, DualOperand<T> S>
constexpr Dual<T, N> operator-(const S& b, const Dual<T, N>& a) {
  Dual<T, N> r = -a;
  r.v += b;
  return r;
}
template <typename T, int N, DualOperand<T> S>
constexpr Dual<T, N> operator*(Dual<T, N> a, const S& b) {
  a.v *= b;
  for (int i = 0; i < N; ++i) a.d[i] *= b;
  return a;
}
template <typename T, int N, DualOperand<T> S>
constexpr Dual<T, N> operator*(const S& b, Dual<T, N> a) {
  return a * b;
}
template <typename T, int N, DualOperand<T> S>
constexpr Dual<T, N> operator/(Dual<T, N> a, const S& b) {
  const T inv = T(1.0) / T(b);
  return a * inv;
}
template <typename T, int N, DualOperand<T> S>
constexpr Dual<T, N> operator/(const S& b, const Dual<T, N>& a) {
  const T inv = T(1.0) / a.v;
  const T f = T(b) * inv;
  return chain(a, f, -f * inv);
}

// ------------------------------------------------------------------ comparison (by value)
#define FIELDGUIDE_DUAL_COMPARE(op)                                      \
  template <typename T, int N>                                           \
  constexpr bool operator op(const Dual<T, N>& a, const Dual<T, N>& b) { \
    return value_of(a) op value_of(b);                                   \
  }                                                                      \
  template <typename T, int N, DualOperand<T> S>                         \
  constexpr bool operator op(const Dual<T, N>& a, const S& b) {          \
    return value_of(a) op value_of(b);                                   \
  }                                                                      \
  template <typename T, int N, DualOperand<T> S>                         \
  constexpr bool operator op(const S& a, const Dual<T, N>& b) {          \
    return value_of(a) op value_of(b);                                   \
  }
FIELDGUIDE_DUAL_COMPARE(<)
FIELDGUIDE_DUAL_COMPARE(<=)
FIELDGUIDE_DUAL_COMPARE(>)
FIELDGUIDE_DUAL_COMPARE(>=)
FIELDGUIDE_DUAL_COMPARE(==)
FIELDGUIDE_DUAL_COMPARE(!=)
#undef FIELDGUIDE_DUAL_COMPARE

// ------------------------------------------------------------------ elementary functions
// Each is written against T so that nesting composes: the inner calls resolve
// to std:: for double and to these overloads for an inner Dual.
template <typename T, int N>
Dual<T, N> sin(const Dual<T, N>& x) {
  using std::cos, std::sin;
  return chain(x, T(sin(x.v)), T(cos(x.v)));
}
template <typename T, int N>
Dual<T, N> cos(const Dual<T, N>& x) {
  using std::cos, std::sin;
  return chain(x, T(cos(x.v)), T(-sin(x.v)));
}
template <typename T, int N>
Dual<T, N> tan(const Dual<T, N>& x) {
  using std::tan;
  const T t = tan(x.v);
  return chain(x, t, T(1.0 + t * t));
}
template <typename T, int N>
Dual<T, N> exp(const Dual<T, N>& x) {
  using std::exp;
  const T e = exp(x.v);
  return chain(x, e, e);
}
template <typename T, int N>
Dual<T, N> log(const Dual<T, N>& x) {
  using std::log;
  return chain(x, T(log(x.v)), T(1.0 / x.v));
}
template <typename T, int N>
Dual<T, N> sqrt(const Dual<T, N>& x) {
  using std::sqrt;
  const T s = sqrt(x.v);
  return chain(x, s, T(0.5 / s));
}
template <typename T, int N>
Dual<T, N> cbrt(const Dual<T, N>& x) {
  using std::cbrt;
  const T c = cbrt(x.v);
  return chain(x, c, T(1.0 / (3.0 * c * c)));
}
template <typename T, int N>
Dual<T, N> atan(const Dual<T, N>& x) {
  using std::atan;
  return chain(x, T(atan(x.v)), T(1.0 / (1.0 + x.v * x.v)));
}
template <typename T, int N>
Dual<T, N> asin(const Dual<T, N>& x) {
  using std::asin, std::sqrt;
  return chain(x, T(asin(x.v)), T(1.0 / sqrt(1.0 - x.v * x.v)));
}
template <typename T, int N>
Dual<T, N> acos(const Dual<T, N>& x) {
  using std::acos, std::sqrt;
  return chain(x, T(acos(x.v)), T(-1.0 / sqrt(1.0 - x.v * x.v)));
}
template <typename T, int N>
Dual<T, N> sinh(const Dual<T, N>& x) {
  using std::cosh, std::sinh;
  return chain(x, T(sinh(x.v)), T(cosh(x.v)));
}
template <typename T, int N>
Dual<T, N> cosh(const Dual<T, N>& x) {
  using std::cosh, std::sinh;
  return chain(x, T(cosh(x.v)), T(sinh(x.v)));
}
template <typename T, int N>
Dual<T, N> tanh(const Dual<T, N>& x) {
  using std::tanh;
  const T t = tanh(x.v);
  return chain(x, t, T(1.0 - t * t));
}
template <typename T, int N>
Dual<T, N> abs(const Dual<T, N>& x) {
  return x.v < 0.0 ? -x : x;
}
template <typename T, int N>
Dual<T, N> fabs(const Dual<T, N>& x) {
  return abs(x);
}
template <typename T, int N>
Dual<T, N> atan2(const Dual<T, N>& y, const Dual<T, N>& x) {
  using std::atan2;
  const T r2 = x.v * x.v + y.v * y.v;
  Dual<T, N> r(T(atan2(y.v, x.v)));
  for (int i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
  return r;
}
template <typename T, int N, DualOperand<T> S>
Dual<T, N> atan2(const Dual<T, N>& y, const S& x) {
  return atan2(y, Dual<T, N>(x));
}
template <typename T, int N, DualOperand<T> S>
Dual<T, N> atan2(const S& y, const Dual<T, N>& x) {
  return atan2(Dual<T, N>(y), x);
}
/// x^a with a constant exponent.
template <typename T, int N, DualOperand<T> S>
Dual<T, N> pow(const Dual<T, N>& x, const S& a) {
  using std::pow;
  const T p = pow(x.v, a - 1.0);
  return chain(x, T(p * x.v), T(a * p));
}
/// x^y with both varying (x > 0).
template <typename T, int N>
Dual<T, N> pow(const Dual<T, N>& x, const Dual<T, N>& y) {
  return exp(y * log(x));
}
template <typename T, int N, DualOperand<T> S>
Dual<T, N> pow(const S& a, const Dual<T, N>& y) {
  using std::log;
  return exp(y * T(log(T(a))));
}
template <typename T, int N>
Dual<T, N> max(const Dual<T, N>& a, const Dual<T, N>& b) {
  return a < b ? b : a;
}
template <typename T, int N>
Dual<T, N> min(const Dual<T, N>& a, const Dual<T, N>& b) {
  return b < a ? b : a;
}
template <typename T, int N>
bool isfinite(const Dual<T, N>& x) {
  using std::isfinite;
  if (!isfinite(x.v)) return false;
  for (const T& di : x.d)
    if (!isfinite(di)) return false;
  return true;
}

template <typename T, int N>
std::ostream& operator<<(std::ostream& os, const Dual<T, N>& x) {
  return os << value_of(x);
}

/// `using namespace fieldguide::math;` makes sin, cos, ... resolve for both
/// double and dual scalars in user functors.
namespace math {
using fieldguide::abs;
using fieldguide::acos;
using fieldguide::asin;
using fieldguide::atan;
using fieldguide::atan2;
using fieldguide::cbrt;
using fieldguide::cos;
using fieldguide::cosh;
using fieldguide::exp;
using fieldguide::fabs;
using fieldguide::isfinite;
using fieldguide::log;
using fieldguide::pow;
using fieldguide::sin;
using fieldguide::sinh;
using fieldguide::sqrt;
using fieldguide::tan;
using fieldguide::tanh;
using fieldguide::value_of;
using std::abs;
using std::acos;
using std::asin;
using std::atan;
using std::atan2;
using std::cbrt;
using std::cos;
using std::cosh;
using std::exp;
using std::fabs;
using std::isfinite;
using std::log;
using std::pow;
using std::sin;
using std::sinh;
using std::sqrt;
using std::tan;
using std::tanh;
}  // namespace math

/// Number of directions carried per pass. Derivatives of larger functions are
/// taken in chunks of this many directions (Ceres' "stride" idea), so any
/// runtime size is handled without heap-allocated derivative vectors.
inline constexpr int kDualChunk = 8;
using Dual1 = Dual<double, kDualChunk>;
using Dual2 = Dual<Dual1, kDualChunk>;

}  // namespace fieldguide
