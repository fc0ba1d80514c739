// exp(x) for x ≤ 0 from +, −, × and an integer conversion only, so that the
// same operations written in C (portable_exp_c_source) give the same bits on
// any IEEE-754 machine without libm. The kriging predictor uses it: its sum
// Σ γᵢ rᵢ can amplify a one-ulp difference in rᵢ by the condition of R, and a
// law exported to C must agree with the library's to rounding, not to libm's
// implementation of exp.
//
// Method: x = k ln 2 + r with |r| ≤ ln 2 / 2 (ln 2 split in two parts, the
// first exact in k · ln2_hi), e^r by its Taylor polynomial of degree 13
// (truncation < 1e-17 relative), scaled by 2^k built from its bits. Accurate
// to about 2 ulp; x below −708 counts as −708 (e^−708 ≈ 3.3e−308).
// Needs round-to-nearest and no fused multiply-add contraction (compile with
// -ffp-contract=off where the compiler would fuse).
#pragma once

#include <bit>
#include <cstdint>
#include <string>

namespace fieldguide {

namespace portable_exp_detail {
inline constexpr double kInvLn2 = 1.4426950408889634;
inline constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 32 trailing zero bits
inline constexpr double kLn2Lo = 1.90821492927058770002e-10;
inline constexpr double kLowest = -708.0;
/// 1/n! for n = 13 down to 0 (Horner order).
inline constexpr double kTaylor[14] = {1.0 / 6227020800.0,
                                       1.0 / 479001600.0,
                                       1.0 / 39916800.0,
                                       1.0 / 3628800.0,
                                       1.0 / 362880.0,
                                       1.0 / 40320.0,
                                       1.0 / 5040.0,
                                       1.0 / 720.0,
                                       1.0 / 120.0,
                                       1.0 / 24.0,
                                       1.0 / 6.0,
                                       0.5,
                                       1.0,
                                       1.0};
}  // namespace portable_exp_detail

/// e^x for x in [−708, 0] (see the file comment): no branch and no select,
/// so that a loop of these vectorizes. Outside that range the result is
/// meaningless; portable_exp clamps first.
inline double portable_exp_core(double x) {
  using namespace portable_exp_detail;
  const int k = static_cast<int>(x * kInvLn2 - 0.5);  // round to nearest for x ≤ 0
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  double p = kTaylor[0];
  for (int i = 1; i < 14; ++i) p = p * r + kTaylor[i];
  return p * std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
}

/// e^x with x clamped to [−708, 0] (so e^−708 ≈ 3.3e−308 for anything below,
/// 1 for anything above); NaN for NaN.
inline double portable_exp(double x) {
  if (x != x) return x;
  if (x < portable_exp_detail::kLowest) x = portable_exp_detail::kLowest;
  if (x > 0.0) x = 0.0;
  return portable_exp_core(x);
}

/// The same function as C99 source defining `static double NAME(double x)`,
/// with the constants printed exactly (needs <stdint.h>).
std::string portable_exp_c_source(const std::string& name);

}  // namespace fieldguide
