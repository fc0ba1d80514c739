#include "fieldguide/numerics/portable_exp.hpp"

#include <cstdio>
#include <sstream>

namespace fieldguide {

namespace {
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

std::string portable_exp_c_source(const std::string& name) {
  using namespace portable_exp_detail;
  std::ostringstream c;
  c << "/* e^x for x <= 0 without libm: x = k ln2 + r, Taylor polynomial of degree 13 in r,\n"
    << " * times 2^k from its bits; x clamped to [-708, 0]. The operations of fieldguide's own\n"
    << " * predictor, in the same order, so the two agree bit for bit. */\n"
    << "static double " << name << "(double x) {\n"
    << "  static const double taylor[14] = {";
  for (int i = 0; i < 14; ++i)
    c << (i % 4 == 0 ? "\n    " : " ") << exact(kTaylor[i]) << (i < 13 ? "," : "");
  c << "};\n"
    << "  double r, p;\n"
    << "  union {\n    uint64_t bits;\n    double value;\n  } scale;\n  int k, i;\n"
    << "  if (x != x) return x;\n"
    << "  if (x < " << exact(kLowest) << ") x = " << exact(kLowest) << ";\n"
    << "  if (x > 0.0) x = 0.0;\n"
    << "  k = (int)(x * " << exact(kInvLn2) << " - 0.5);\n"
    << "  r = (x - k * " << exact(kLn2Hi) << ") - k * " << exact(kLn2Lo) << ";\n"
    << "  p = taylor[0];\n"
    << "  for (i = 1; i < 14; ++i) p = p * r + taylor[i];\n"
    << "  scale.bits = (uint64_t)(k + 1023) << 52;\n"
    << "  return p * scale.value;\n}\n";
  return c.str();
}

}  // namespace fieldguide
