// Explicit ODE integration: adaptive Dormand–Prince 5(4) with dense output
// and event location, and fixed-step classical RK4.
//
// Why our own DOPRI5 rather than Boost.odeint's runge_kutta_dopri5:
//  * it is templated on the state scalar, so dual numbers flow through it and
//    shooting methods get exact sensitivities of the final state;
//  * every outcome (step limit, step-size underflow, NaN/Inf from the model,
//    an event) is a returned status, never an exception, which is what the
//    swarm needs when thousands of particles hit bad regions;
//  * events are located on the 4th-order continuous extension (Hairer's
//    contd5) and the step loop allocates nothing.
// tests/test_ode.cpp checks it against Boost.odeint on the same problems.
//
// The right-hand side is any callable rhs(double t, std::span<const T> x,
// std::span<T> dx).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "fieldguide/core/dual.hpp"

namespace fieldguide {

/// How an integration ended.
enum class OdeStatus {
  Success,        ///< reached t1
  Event,          ///< an event function crossed zero; t and x are at the crossing
  StepLimit,      ///< max_steps accepted steps taken before t1
  StepUnderflow,  ///< the step size fell below the round-off limit (stiff or singular)
  NonFinite       ///< the right-hand side returned NaN or Inf
};
/// "success", "event", "step_limit", "step_underflow", "non_finite".
const char* to_string(OdeStatus s);

/// Tolerances and limits of the adaptive integrators.
struct OdeOptions {
  double rtol = 1e-8;         ///< relative tolerance per component
  double atol = 1e-10;        ///< absolute tolerance per component
  double initial_step = 0.0;  ///< 0 = chosen automatically (Hairer's estimate)
  double max_step = std::numeric_limits<double>::infinity();
  long max_steps = 1'000'000;  ///< accepted steps before StepLimit
};

/// Work done by one integration.
struct OdeStats {
  long steps = 0;        ///< accepted steps
  long rejected = 0;     ///< rejected steps
  long evaluations = 0;  ///< right-hand-side calls
};

template <typename T>
/// End state of an integration; `message` says why it stopped early.
struct OdeResult {
  OdeStatus status = OdeStatus::Success;
  double t = 0.0;    ///< where integration stopped
  std::vector<T> x;  ///< state at t
  OdeStats stats;
  std::string message;  ///< empty on success; otherwise what happened and what to try
  bool ok() const { return status == OdeStatus::Success || status == OdeStatus::Event; }
};

/// One accepted DOPRI5 step with its continuous extension; valid only during
/// the observer call.
template <typename T>
struct DenseStep {
  double t0 = 0.0, h = 0.0;
  std::span<const T> x0, x1;
  std::span<const T> r2, r3, r4, r5;  // Hairer's rcont2..rcont5
  double t1() const { return t0 + h; }
  /// Interpolated state at t in [t0, t0 + h].
  void evaluate(double t, std::span<T> out) const {
    const double th = (t - t0) / h, th1 = 1.0 - th;
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = x0[i] + th * (r2[i] + th1 * (r3[i] + th * (r4[i] + th1 * r5[i])));
  }
};

/// Event function g(t, x); integration stops where g changes sign.
struct NoEvent {};
/// Observer called after each accepted step with the DenseStep.
struct NoObserver {};

namespace detail {
template <typename T>
bool all_finite(std::span<const T> v) {
  using fieldguide::math::isfinite;
  for (const T& a : v)
    if (!isfinite(a)) return false;
  return true;
}
template <typename T>
double error_norm(std::span<const T> err, std::span<const T> x0, std::span<const T> x1, double rtol,
                  double atol) {
  double s = 0.0;
  for (std::size_t i = 0; i < err.size(); ++i) {
    const double sc = atol + rtol * std::max(std::abs(value_of(x0[i])), std::abs(value_of(x1[i])));
    const double e = value_of(err[i]) / sc;
    s += e * e;
  }
  return err.empty() ? 0.0 : std::sqrt(s / static_cast<double>(err.size()));
}
}  // namespace detail

namespace detail {
// Dormand & Prince (1980) coefficients, as in Hairer, Nørsett & Wanner.
namespace dp5 {
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
}  // namespace dp5

// The integrator's vectors, carved out of one allocation: the stages k1..k7,
// the trial states y (5th order) and y1 (stage 6), the error estimate, the
// continuous extension r2..r5 and the state at an event.
template <typename T>
struct Dopri5Work {
  std::vector<T> buf;
  std::span<T> k1, k2, k3, k4, k5, k6, k7, y, y1, err, r2, r3, r4, r5, xe;
  Dopri5Work(const Dopri5Work&) = delete;  // the spans point into buf
  Dopri5Work& operator=(const Dopri5Work&) = delete;
  explicit Dopri5Work(std::size_t n) : buf(n * 15) {
    std::span<T>* slots[] = {&k1, &k2,  &k3, &k4, &k5, &k6, &k7, &y,
                             &y1, &err, &r2, &r3, &r4, &r5, &xe};
    for (std::size_t k = 0; k < 15; ++k) *slots[k] = std::span<T>(buf.data() + k * n, n);
  }
};

// Hairer's hinit: a first step from the sizes of x, f(t, x) = k1 and of f
// after a trial Euler step (k2, which it overwrites, as y).
template <typename T, typename Call>
double hairer_initial_step(Call& call, double t, double t1, double dir, std::span<const T> x,
                           Dopri5Work<T>& w, const OdeOptions& opt) {
  const std::size_t n = x.size();
  double dn0 = 0, dn1 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double sc = opt.atol + opt.rtol * std::abs(value_of(x[i]));
    dn0 += std::pow(value_of(x[i]) / sc, 2);
    dn1 += std::pow(value_of(w.k1[i]) / sc, 2);
  }
  dn0 = std::sqrt(dn0 / std::max<std::size_t>(n, 1));
  dn1 = std::sqrt(dn1 / std::max<std::size_t>(n, 1));
  double h0 = (dn0 < 1e-5 || dn1 < 1e-5) ? 1e-6 : 0.01 * dn0 / dn1;
  h0 = std::min(h0, std::abs(t1 - t));
  for (std::size_t i = 0; i < n; ++i) w.y[i] = x[i] + dir * h0 * w.k1[i];
  double dn2 = 0;
  if (call(t + dir * h0, w.y, w.k2)) {
    for (std::size_t i = 0; i < n; ++i) {
      const double sc = opt.atol + opt.rtol * std::abs(value_of(x[i]));
      dn2 += std::pow(value_of(w.k2[i] - w.k1[i]) / sc, 2);
    }
    dn2 = std::sqrt(dn2 / std::max<std::size_t>(n, 1)) / h0;
  } else {
    dn2 = 1e10;
  }
  const double dm = std::max(dn1, dn2);
  const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 0.2);
  return std::min(100.0 * h0, h1);
}

// The first step: the caller's, else Hairer's estimate, within max_step and
// the interval.
template <typename T, typename Call>
double first_step(Call& call, double t0, double t1, double dir, std::span<const T> x,
                  Dopri5Work<T>& w, const OdeOptions& opt) {
  double h = opt.initial_step;
  if (h <= 0.0) h = hairer_initial_step<T>(call, t0, t1, dir, x, w, opt);
  h = std::min({h, opt.max_step, std::abs(t1 - t0)});
  // Hairer's estimate divides by |f|/sc, which a tight atol at a state near
  // zero makes enormous (x ≈ 1e-16 with atol 1e-12: h ≈ 1e-18, below the
  // round-off limit, so the integration failed before its first step). Such
  // an h is never kept: start from a thousandth of the interval instead and
  // let the error control shorten it. Every h the estimate gave that was
  // usable is unchanged.
  const double hmin0 = 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t0));
  if (h < hmin0)
    h = std::min({opt.max_step, std::abs(t1 - t0), std::max(hmin0, 1e-3 * std::abs(t1 - t0))});
  return h;
}

// Stages 2–7 of a trial step hs from (t, x) with k1 = f(t, x): w.y is the
// 5th-order solution and w.k7 = f(t + hs, y) (first same as last). False
// when a stage left the model's domain (NaN or Inf).
template <typename T, typename Call>
bool dopri5_stages(Call& call, double t, double hs, std::span<const T> x, Dopri5Work<T>& w) {
  using namespace dp5;
  const std::size_t n = x.size();
  auto &k1 = w.k1, &k2 = w.k2, &k3 = w.k3, &k4 = w.k4, &k5 = w.k5, &k6 = w.k6, &k7 = w.k7;
  auto &y = w.y, &y1 = w.y1;
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + hs * (a21 * k1[i]);
  finite = finite && call(t + c2 * hs, y, k2);
  for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + hs * (a31 * k1[i] + a32 * k2[i]);
  finite = finite && call(t + c3 * hs, y, k3);
  for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + hs * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
  finite = finite && call(t + c4 * hs, y, k4);
  for (std::size_t i = 0; i < n; ++i)
    y[i] = x[i] + hs * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
  finite = finite && call(t + c5 * hs, y, k5);
  for (std::size_t i = 0; i < n; ++i)
    y1[i] = x[i] + hs * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
  finite = finite && call(t + hs, y1, k6);
  for (std::size_t i = 0; i < n; ++i)
    y[i] = x[i] + hs * (a71 * k1[i] + a73 * k3[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
  finite = finite && call(t + hs, y, k7);
  return finite;
}

// The scaled RMS norm of the embedded 4th-order error estimate (in w.err).
template <typename T>
double dopri5_error(double hs, std::span<const T> x, Dopri5Work<T>& w, const OdeOptions& opt) {
  using namespace dp5;
  for (std::size_t i = 0; i < x.size(); ++i)
    w.err[i] = hs * (e1 * w.k1[i] + e3 * w.k3[i] + e4 * w.k4[i] + e5 * w.k5[i] + e6 * w.k6[i] +
                     e7 * w.k7[i]);
  return error_norm<T>(w.err, x, w.y, opt.rtol, opt.atol);
}

// Hairer's contd5 coefficients r2..r5 of an accepted step from x to w.y.
template <typename T>
void dopri5_dense(double hs, std::span<const T> x, Dopri5Work<T>& w) {
  using namespace dp5;
  for (std::size_t i = 0; i < x.size(); ++i) {
    w.r2[i] = w.y[i] - x[i];
    w.r3[i] = hs * w.k1[i] - w.r2[i];
    w.r4[i] = w.r2[i] - hs * w.k7[i] - w.r3[i];
    w.r5[i] = hs * (d1 * w.k1[i] + d3 * w.k3[i] + d4 * w.k4[i] + d5 * w.k5[i] + d6 * w.k6[i] +
                    d7 * w.k7[i]);
  }
}

// Where g crosses zero between ta (g = ga) and tb (g = gb, of the other
// sign): Illinois-modified regula falsi on the step's dense output, `xe` its
// scratch state.
template <typename T, typename Event>
double locate_event(const DenseStep<T>& step, Event& event, double ta, double tb, double ga,
                    double gb, std::span<T> xe) {
  int side = 0;
  for (int it = 0; it < 100 && std::abs(tb - ta) > 1e-14 * std::max(1.0, std::abs(tb)); ++it) {
    double tc = (ta * gb - tb * ga) / (gb - ga);
    if (!(std::min(ta, tb) < tc && tc < std::max(ta, tb))) tc = 0.5 * (ta + tb);
    step.evaluate(tc, xe);
    const double gc = event(tc, std::span<const T>(xe));
    if (gc == 0.0) return tc;
    if ((gc < 0.0) == (gb < 0.0)) {
      tb = tc;
      gb = gc;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      ta = tc;
      ga = gc;
      if (side == +1) gb *= 0.5;
      side = +1;
    }
  }
  return tb;
}

// The factor of the next step after an accepted one of error norm en:
// 0.9 en^(−1/5) within [0.2, 5], and no growth right after a rejection.
inline double step_growth(double en, bool last_rejected) {
  const double fac = en > 0.0 ? 0.9 * std::pow(en, -0.2) : 5.0;
  return std::clamp(fac, 0.2, last_rejected ? 1.0 : 5.0);
}

// res, ended early at t with status s and its message.
template <typename T>
OdeResult<T> stopped(OdeResult<T>& res, OdeStatus s, double t, std::string message) {
  res.status = s;
  res.t = t;
  res.message = std::move(message);
  return res;
}

// Why the step loop stops before a step of size h from t (the step limit,
// or a step below round-off at t, hmin); Success to go on.
inline OdeStatus step_refused(long steps, double h, double hmin, const OdeOptions& opt) {
  if (steps >= opt.max_steps) return OdeStatus::StepLimit;
  if (h < hmin) return OdeStatus::StepUnderflow;
  return OdeStatus::Success;
}

// What to tell the caller about a step_refused status at t (built only
// when the integration stops, not on every step).
inline std::string refusal_message(OdeStatus s, double t, double t1, const OdeOptions& opt) {
  if (s == OdeStatus::StepLimit)
    return "step limit of " + std::to_string(opt.max_steps) +
           " reached at t = " + std::to_string(t) + " before t1 = " + std::to_string(t1) +
           "; raise max_steps or loosen rtol/atol";
  return "step size underflow at t = " + std::to_string(t) +
         " (the solution may blow up or the problem is stiff there)";
}

// True when g changed sign over the accepted `step` (ending at t_new): res
// then holds the state and time of the crossing (status Event). Otherwise
// g_prev moves on to the step's end.
template <typename T, typename Event>
bool stopped_at_event(const DenseStep<T>& step, Event& event, double t_new, double& g_prev,
                      std::span<T> xe, OdeResult<T>& res) {
  const double g_new = event(t_new, step.x1);
  if (!((g_prev < 0.0 && g_new >= 0.0) || (g_prev > 0.0 && g_new <= 0.0))) {
    g_prev = g_new;
    return false;
  }
  const double te = locate_event<T>(step, event, step.t0, t_new, g_prev, g_new, xe);
  step.evaluate(te, xe);
  std::copy(xe.begin(), xe.end(), res.x.begin());
  res.t = te;
  res.status = OdeStatus::Event;
  return true;
}
}  // namespace detail

/// Integrates x' = rhs(t, x) from t0 to t1 (t1 > t0 or t1 < t0).
template <typename T, typename Rhs, typename Observer = NoObserver, typename Event = NoEvent>
OdeResult<T> integrate_dopri5(Rhs&& rhs, double t0, double t1, std::span<const T> x0,
                              const OdeOptions& opt = {}, Observer&& observer = {},
                              Event&& event = {}) {
  constexpr bool kHasEvent = !std::is_same_v<std::decay_t<Event>, NoEvent>;
  constexpr bool kHasObserver = !std::is_same_v<std::decay_t<Observer>, NoObserver>;
  OdeResult<T> res;
  res.x.assign(x0.begin(), x0.end());
  res.t = t0;
  if (t1 == t0) return res;
  const double dir = t1 > t0 ? 1.0 : -1.0;
  detail::Dopri5Work<T> w(x0.size());
  std::span<T> x = res.x;
  auto call = [&](double t, std::span<const T> xs, std::span<T> dx) {
    rhs(t, xs, dx);
    ++res.stats.evaluations;
    return detail::all_finite<T>(dx);
  };
  auto fail = [&res](OdeStatus s, double t, std::string msg) {
    return detail::stopped(res, s, t, std::move(msg));
  };
  double t = t0;
  if (!detail::all_finite<T>(x))
    return fail(OdeStatus::NonFinite, t, "initial state is not finite");
  if (!call(t, x, w.k1))
    return fail(OdeStatus::NonFinite, t,
                "right-hand side returned NaN/Inf at the initial state (t = " + std::to_string(t) +
                    "); check the model's domain (division by zero?)");
  double h = detail::first_step<T>(call, t0, t1, dir, x, w, opt);
  double g_prev = 0.0;
  if constexpr (kHasEvent) g_prev = event(t, std::span<const T>(x));
  bool last_rejected = false;
  for (;;) {
    const double hmin = 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t));
    if (const OdeStatus s = detail::step_refused(res.stats.steps, h, hmin, opt);
        s != OdeStatus::Success)
      return fail(s, t, detail::refusal_message(s, t, t1, opt));
    const bool final_step = std::abs(t1 - t) <= h * (1.0 + 1e-12);
    if (final_step) h = std::abs(t1 - t);
    const double hs = dir * h;
    const bool finite = detail::dopri5_stages<T>(call, t, hs, x, w);
    const double en =
        finite ? detail::dopri5_error<T>(hs, x, w, opt) : std::numeric_limits<double>::quiet_NaN();
    if (!(en <= 1.0)) {
      // Rejected. A trial stage that left the model's domain retries with a
      // much smaller step.
      ++res.stats.rejected;
      h *= !finite ? 0.1 : std::isfinite(en) ? std::max(0.2, 0.9 * std::pow(en, -0.2)) : 0.1;
      if (!finite && h < hmin)
        return fail(OdeStatus::NonFinite, t,
                    "right-hand side returned NaN/Inf near t = " + std::to_string(t) +
                        "; the trajectory leaves the model's domain");
      last_rejected = true;
      continue;
    }
    // Accepted: build the continuous extension before overwriting x.
    detail::dopri5_dense<T>(hs, x, w);
    ++res.stats.steps;
    const double t_new = final_step ? t1 : t + hs;
    DenseStep<T> step{t, hs, x, w.y, w.r2, w.r3, w.r4, w.r5};
    // The observer does not see the step that contains an event (its end
    // lies past the event); the state at the event is the result.
    if constexpr (kHasEvent)
      if (detail::stopped_at_event<T>(step, event, t_new, g_prev, w.xe, res)) return res;
    if constexpr (kHasObserver) observer(step);
    std::copy(w.y.begin(), w.y.end(), x.begin());
    std::copy(w.k7.begin(), w.k7.end(), w.k1.begin());  // FSAL
    t = t_new;
    if (final_step) {
      res.t = t1;
      return res;
    }
    h = std::min(h * detail::step_growth(en, last_rejected), opt.max_step);
    last_rejected = false;
  }
}

/// Classical fixed-step RK4 with `steps` equal steps from t0 to t1.
template <typename T, typename Rhs>
OdeResult<T> integrate_rk4(Rhs&& rhs, double t0, double t1, std::span<const T> x0, int steps) {
  const std::size_t n = x0.size();
  OdeResult<T> res;
  res.x.assign(x0.begin(), x0.end());
  res.t = t0;
  if (steps <= 0) {
    res.status = OdeStatus::StepLimit;
    res.message = "RK4 needs at least one step";
    return res;
  }
  std::vector<T> buf(5 * n);
  std::span<T> x = res.x, k1(buf.data(), n), k2(buf.data() + n, n), k3(buf.data() + 2 * n, n),
               k4(buf.data() + 3 * n, n), y(buf.data() + 4 * n, n);
  const double h = (t1 - t0) / steps;
  for (int s = 0; s < steps; ++s) {
    const double t = t0 + s * h;
    rhs(t, std::span<const T>(x), k1);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + 0.5 * h * k1[i];
    rhs(t + 0.5 * h, std::span<const T>(y), k2);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + 0.5 * h * k2[i];
    rhs(t + 0.5 * h, std::span<const T>(y), k3);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + h * k3[i];
    rhs(t + h, std::span<const T>(y), k4);
    res.stats.evaluations += 4;
    for (std::size_t i = 0; i < n; ++i)
      x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    ++res.stats.steps;
    if (!detail::all_finite<T>(x)) {
      res.status = OdeStatus::NonFinite;
      res.t = t + h;
      res.message = "state became NaN/Inf at t = " + std::to_string(t + h);
      return res;
    }
  }
  res.t = t1;
  return res;
}

}  // namespace fieldguide
