#include "fieldguide/core/digest.hpp"

#include <cstdio>

namespace fieldguide {

Digest& Digest::add(std::string_view bytes) {
  for (unsigned char c : bytes) {
    h_ ^= c;
    h_ *= 0x100000001b3ULL;  // the FNV-1a 64-bit prime
  }
  return *this;
}

Digest& Digest::add(std::span<const double> numbers) {
  return add(std::string_view(reinterpret_cast<const char*>(numbers.data()),
                              numbers.size() * sizeof(double)));
}

std::string Digest::hex() const {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h_));
  return b;
}

}  // namespace fieldguide
