// A transcription term written for double only: the transcription could not
// take its derivatives with the dual numbers.
#include <span>

#include "fieldguide/transcribe/transcription_terms.hpp"

int main() {
  auto term = fieldguide::node_constraint(
      "double only", [](std::span<const double> z, std::span<double> out) { out[0] = z[1]; },
      {0.0}, {1.0});
  (void)term;
}
