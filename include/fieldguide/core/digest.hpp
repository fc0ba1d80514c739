// A short fingerprint of bytes, for files that must know whether they were
// written by the same inputs (a Monte Carlo journal, say). FNV-1a, 64 bits:
// fast and stable across builds and machines; not a cryptographic hash, so
// it tells accidental mismatches apart, not deliberate forgeries.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace fieldguide {

class Digest {
 public:
  Digest& add(std::string_view bytes);
  /// The numbers' bytes (the machine's byte order, as in one build's files).
  Digest& add(std::span<const double> numbers);
  std::uint64_t value() const { return h_; }
  /// 16 lowercase hexadecimal digits.
  std::string hex() const;

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;  // the FNV-1a offset basis
};

}  // namespace fieldguide
